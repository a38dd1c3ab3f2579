# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: pid-realistic-track_lag_realistic-s0
# storage: sqlite:///results/tune25c/gains_pid_realistic.optuna.db
# trial: 180
# cost: 4.331397584204187
# cost_terms: {"activity": 0.022736259631298193, "att_max": 1.6583645050947298, "att_rms": 0.6906720089949698, "divergence": 0.0, "limit": 0.0, "pos_max": 1.7104134256820822, "pos_rms": 0.24921138480110738}
# raw_terms: {"activity": 0.4547251926259638, "activity_available": true, "att_max": 3.3167290101894595, "att_rms": 0.6906720089949698, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.0855206712841041, "pos_rms": 0.024921138480110735}
# controller: pid
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_realistic.yaml (sha1 577b00e5410a)
# training_runs: ["train_helix_climb_ramp/s0", "train_helix_descend_gust/s0", "train_hover_payload_gust/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025/s0"]
# trials: 256
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.angle_p": [0.25, 4.0], "attitude.rate_i": [0.25, 4.0], "attitude.rate_p": [0.25, 4.0], "position.pos_p.h": [0.25, 4.0], "position.pos_p.v": [0.25, 4.0], "velocity.vel_i.h": [0.25, 4.0], "velocity.vel_i.v": [0.25, 4.0], "velocity.vel_p.h": [0.25, 4.0], "velocity.vel_p.v": [0.25, 4.0]}
# multipliers: {"attitude.angle_p": 2.3336353673708774, "attitude.rate_i": 0.4963952828356406, "attitude.rate_p": 0.7375886618325802, "position.pos_p.h": 2.3044058843244803, "position.pos_p.v": 1.9498308938595397, "velocity.vel_i.h": 1.6313770560181524, "velocity.vel_i.v": 0.36188452451378345, "velocity.vel_p.h": 0.9037952935690864, "velocity.vel_p.v": 1.2156617965261525}
# base_gains: /work/wt25c/feso_smc_controller_pkg/config/gains_track6r_pid.yaml
# cost_weights: {"activity_weight": 0.05, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 256a69b
# search_space_rule: per_axis
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 256
# trials_done: 256
# converged: False: best 4.3314 after 256 trials, 4.38771 after 171 (1.283 %)
# cut: stopped by hand at 2026-12-24 22:44 UTC after 252 trials (4 left running were re-evaluated when the file was written: 256), before the 400-trial minimum of the stop rule above, at the session's deadline for studies (22:50 UTC; load 12-21 on this 2-core machine, run at nice 5 with --workers 2 beside other sessions' studies and benchmarks: 9-41 s a trial); its converged line judges the trials done. Run again from the start (issue 25 C) with the first run's flags after its storage was lost: its first 134 trials repeat the first run's best-cost curve (4.4565 at trial 132). Best-cost curve 5.634 / 4.847 / 4.656 / 4.580 / 4.388 / 4.331 / 4.331 at 26 / 51 / 85 / 128 / 171 / 205 / 256. Base: gains_track6r_pid.yaml (the training set's base_gains track6r, as for every tracklag6r type), whose outer-loop gains are the hand set's at the x4 edge the track6r study ended on, so this study's [1/4, 4] range reaches x16 of the hand set there (docs/results.md "pid")
# shipped as gain set tracklag6r by `scripts/tune_study.py ship-cascade` from results/tune25c/gains_pid_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: pid
    gain_table: tracklag6r
    attitude:
      angle_p: [17.50789, 17.50789, 17.50789]
      rate_max: [2.0, 2.0, 2.0]
      rate_p: [0.02944654, 0.03960052, 0.07006246]
      rate_i: [0.1436492, 0.1931833, 0.3417859]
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
      pos_p: [2.126688, 2.126688, 7.555421]
      vel_ff: [1.0, 1.0, 1.0]
    velocity:
      vel_p: [3.593704, 3.593704, 9.490308]
      vel_i: [1.866333, 1.866333, 0.1880715]
      vel_d: [0.0, 0.0, 0.0]
      vel_imax: [2.0, 2.0, 4.0]
      filt_e_hz: [0.0, 0.0, 0.0]
      filt_d_hz: [5.0, 5.0, 5.0]
      accel_ff: [1.0, 1.0, 1.0]
    collective: {trim_rad: 0.1186795, per_accel: 0.0092}
