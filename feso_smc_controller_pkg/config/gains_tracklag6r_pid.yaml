# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: pid-realistic-track_lag_realistic-s0
# storage: sqlite:///results/tune25b/gains_pid_realistic.optuna.db
# trial: 132
# cost: 4.4565136810055765
# cost_terms: {"activity": 0.022728382748786996, "att_max": 1.6091361369587716, "att_rms": 0.664689894396795, "divergence": 0.0, "limit": 0.0, "pos_max": 1.8787362098676637, "pos_rms": 0.28122305703355865}
# raw_terms: {"activity": 0.4545676549757399, "activity_available": true, "att_max": 3.218272273917543, "att_rms": 0.664689894396795, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.0939368104933832, "pos_rms": 0.028122305703355867}
# controller: pid
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_realistic.yaml (sha1 577b00e5410a)
# training_runs: ["train_helix_climb_ramp/s0", "train_helix_descend_gust/s0", "train_hover_payload_gust/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025/s0"]
# trials: 134
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.angle_p": [0.25, 4.0], "attitude.rate_i": [0.25, 4.0], "attitude.rate_p": [0.25, 4.0], "position.pos_p.h": [0.25, 4.0], "position.pos_p.v": [0.25, 4.0], "velocity.vel_i.h": [0.25, 4.0], "velocity.vel_i.v": [0.25, 4.0], "velocity.vel_p.h": [0.25, 4.0], "velocity.vel_p.v": [0.25, 4.0]}
# multipliers: {"attitude.angle_p": 2.488067363492646, "attitude.rate_i": 0.49207422234940396, "attitude.rate_p": 0.7027624867544336, "position.pos_p.h": 2.0732138035411194, "position.pos_p.v": 1.8737947134044743, "velocity.vel_i.h": 1.5336387068761155, "velocity.vel_i.v": 0.3647027652197318, "velocity.vel_p.h": 0.8847798239850665, "velocity.vel_p.v": 1.0605962456959825}
# base_gains: /work/wt25b/feso_smc_controller_pkg/config/gains_track6r_pid.yaml
# cost_weights: {"activity_weight": 0.05, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 46be61c
# search_space_rule: per_axis
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 134
# trials_done: 134
# converged: False: best 4.45651 after 134 trials, 4.65569 after 90 (4.278 %)
# cut: stopped by hand at 2026-12-24 19:24 UTC after 132 trials (2 left running were re-evaluated when the file was written: 134), before the 400-trial minimum of the stop rule above, to leave the session's time for the verdict campaigns (load 15-24 on this 2-core machine, run at nice 19 behind other studies: 16 s a trial); its converged line judges the trials done. Base: gains_track6r_pid.yaml (the training set's base_gains track6r, as for every tracklag6r type), whose outer-loop gains are the hand set's at the x4 edge the track6r study ended on, so this study's [1/4, 4] range reaches x16 of the hand set there (docs/results.md "pid")
# shipped as gain set tracklag6r by `scripts/tune_study.py ship-cascade` from results/tune25b/gains_pid_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: pid
    gain_table: tracklag6r
    attitude:
      angle_p: [18.6665, 18.6665, 18.6665]
      rate_max: [2.0, 2.0, 2.0]
      rate_p: [0.02805618, 0.03773073, 0.06675438]
      rate_i: [0.1423987, 0.1915017, 0.3388107]
      rate_d: [0.0, 0.0, 0.0]
      rate_ff: [0.0, 0.0, 0.0]
      rate_imax: [0.05, 0.05, 0.1]
      i_leak_min: [0.0, 0.0, 0.0]
      i_leak_per_s: [0.0, 0.0, 0.0]
      filt_t_hz: [0.0, 0.0, 0.0]
      filt_e_hz: [0.0, 0.0, 0.0]
      filt_d_hz: [20.0, 20.0, 20.0]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: pid
    gain_table: tracklag6r
    position:
      pos_p: [1.913326, 1.913326, 7.260788]
      vel_ff: [1.0, 1.0, 1.0]
    velocity:
      vel_p: [3.518094, 3.518094, 8.279758]
      vel_i: [1.754518, 1.754518, 0.1895361]
      vel_d: [0.0, 0.0, 0.0]
      vel_imax: [2.0, 2.0, 4.0]
      filt_e_hz: [0.0, 0.0, 0.0]
      filt_d_hz: [5.0, 5.0, 5.0]
      accel_ff: [1.0, 1.0, 1.0]
    collective: {trim_rad: 0.1186795, per_accel: 0.0092}
