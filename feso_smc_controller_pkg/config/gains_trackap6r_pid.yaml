# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: pid-realistic_ap-track_realistic_ap-s0
# storage: sqlite:///results/tune26d/gains_pid_realistic_ap.optuna.db
# trial: 238
# cost: 10.22964381618906
# cost_terms: {"activity": 0.027017996924715577, "att_max": 2.8178117668697933, "att_rms": 1.2790134997409486, "divergence": 0.0, "limit": 0.0, "pos_max": 5.177835740523335, "pos_rms": 0.9279648121302687}
# raw_terms: {"activity": 0.5403599384943115, "activity_available": true, "att_max": 5.635623533739587, "att_rms": 1.2790134997409486, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.2588917870261668, "pos_rms": 0.09279648121302687}
# controller: pid
# profile: realistic_ap
# training_set: heli_sim_pkg/campaigns/train/track_realistic_ap.yaml (sha1 3956e950555f)
# training_runs: ["train_helix_climb_ramp_ap/s0", "train_helix_descend_gust_ap/s0", "train_hover_payload_gust_ap/s0"]
# trials: 252
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.angle_p": [0.25, 4.0], "attitude.rate_i": [0.25, 4.0], "attitude.rate_p": [0.25, 4.0], "position.pos_p.h": [0.25, 4.0], "position.pos_p.v": [0.25, 4.0], "velocity.vel_i.h": [0.25, 4.0], "velocity.vel_i.v": [0.25, 4.0], "velocity.vel_p.h": [0.25, 4.0], "velocity.vel_p.v": [0.25, 4.0]}
# multipliers: {"attitude.angle_p": 3.0861306433050237, "attitude.rate_i": 1.2549569196687238, "attitude.rate_p": 0.928792989792044, "position.pos_p.h": 0.46272586800880006, "position.pos_p.v": 0.367830114512402, "velocity.vel_i.h": 1.2038296825958088, "velocity.vel_i.v": 0.6988015218454972, "velocity.vel_p.h": 1.1162700586194616, "velocity.vel_p.v": 2.4059340164223917}
# base_gains: /work/wt26d/feso_smc_controller_pkg/config/gains_track6rap_pid.yaml
# cost_weights: {"activity_weight": 0.05, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 5b0e7f6
# search_space_rule: per_axis
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 252
# trials_done: 256
# converged: False: best 10.2296 after 256 trials, 10.6028 after 171 (3.519 %)
# shipped as gain set trackap6r by `scripts/tune_study.py ship-cascade` from results/tune26d/gains_pid_realistic_ap.yaml
# CUT at 256 trials for the session's time (issue 26 D, 2026-12-25 00:47-01:57 UTC, nice 15 beside other sessions' studies, load 8-54; trials 0-91 serial, then 4 workers, the study definition unchanged): BELOW the 400-trial minimum, the stop rule not met (3.5 % better than after trial 171); base track6rap (track6r's pid retargeted by b_real, docs/plant.md); the `trials` / `at most 252` above are the --trials of the command that wrote this file at the cut, not the study's budget: the rule's maximum was 800
attitude_controller:
  ros__parameters:
    controller_type: pid
    gain_table: trackap6r
    attitude:
      angle_p: [23.15342, 23.15342, 23.15342]
      rate_max: [2.0, 2.0, 2.0]
      rate_p: [0.004309672, 0.02488904, 0.09317651]
      rate_i: [0.04220944, 0.2437661, 0.9125816]
      rate_d: [0.0, 0.0, 0.0]
      rate_ff: [0.0, 0.0, 0.0]
      rate_imax: [0.005811327043622873, 0.024955859656462437, 0.1056127523922932]
      i_leak_min: [0.0, 0.0, 0.0]
      i_leak_per_s: [0.0, 0.0, 0.0]
      filt_t_hz: [0.0, 0.0, 0.0]
      filt_e_hz: [0.0, 0.0, 0.0]
      filt_d_hz: [20.0, 20.0, 20.0]
      trim_rad: [0.0008428725451569419, 0.0, 0.13927507344198878]
position_controller:
  ros__parameters:
    controller_type: pid
    gain_table: trackap6r
    position:
      pos_p: [0.4270401, 0.4270401, 1.425309]
      vel_ff: [1.0, 1.0, 1.0]
    velocity:
      vel_p: [4.438554, 4.438554, 18.78241]
      vel_i: [1.377209, 1.377209, 0.3631674]
      vel_d: [0.0, 0.0, 0.0]
      vel_imax: [2.0, 2.0, 4.0]
      filt_e_hz: [0.0, 0.0, 0.0]
      filt_d_hz: [5.0, 5.0, 5.0]
      accel_ff: [1.0, 1.0, 1.0]
    collective: {trim_rad: 0.09645602475988953, per_accel: 0.007269111506073698}
