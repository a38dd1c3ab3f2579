# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: pid-realistic-track_lag_judged_active_realistic-s0
# storage: sqlite:///results/tune22g9/gains_pid_realistic.optuna.db
# trial: 417
# cost: 1.7157391591972613
# cost_terms: {"activity": 0.23735790354468925, "att_max": 0.44866729052729704, "att_rms": 0.23066697866139738, "divergence": 0.0, "limit": 0.0, "pos_max": 0.6759413271224934, "pos_rms": 0.12310565934138414}
# raw_terms: {"activity": 1.1867895177234462, "activity_available": true, "att_max": 7.086863116739661, "att_rms": 1.6165338068468331, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.03379706635612467, "pos_rms": 0.012310565934138413}
# controller: pid
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_realistic.yaml (sha1 ad348f6d4f0a)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 2000
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.angle_p": [0.25, 4.0], "attitude.rate_i": [0.25, 4.0], "attitude.rate_p": [0.25, 4.0], "position.pos_p.h": [0.25, 4.0], "position.pos_p.v": [0.25, 4.0], "velocity.vel_i.h": [0.25, 4.0], "velocity.vel_i.v": [0.25, 4.0], "velocity.vel_p.h": [0.25, 4.0], "velocity.vel_p.v": [0.25, 4.0]}
# multipliers: {"attitude.angle_p": 0.7156134494813287, "attitude.rate_i": 0.2909092632309443, "attitude.rate_p": 1.4317057244684182, "position.pos_p.h": 0.5352391121876304, "position.pos_p.v": 1.3798140970233141, "velocity.vel_i.h": 3.6172806973543055, "velocity.vel_i.v": 0.36292655651075095, "velocity.vel_p.h": 3.2370928707395907, "velocity.vel_p.v": 3.1028065237241487}
# base_gains: /work/main/feso_smc_controller_pkg/config/gains_tracklag6r_pid.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: d9d7e07-dirty
# search_space_rule: per_axis_filter
# exported: best of the 448 finished trials, written at 2026-12-25 07:35 UTC by --export-best without running a trial (4 asked but unfinished then: ignored)
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 2000
# trials_done: 448
# converged: False: best 1.71574 after 448 trials, 1.74147 after 299 (1.478 %)
# resumed: the 22 G study of tracklag9r (exported there at 24 trials) resumed 2026-12-25 from 06:24 UTC from a copy of its storage with the same definition (--trials 2000 --until-converged 0.01 --min-trials 400 --seed 0 --batch 4, --workers 1, nice 5-12; beside the stage-2 studies, load 2-5); stopped by hand at 07:35 UTC at 448 trials, NOT converged (1.48 % better over the last third): pid runs on the Python loop, ~5 trials/min here
# shipped as gain set tracklag12r by `scripts/tune_study.py ship-cascade` from results/tune22g9/gains_pid_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: pid
    gain_table: tracklag12r
    attitude:
      angle_p: [12.52888, 12.52888, 12.52888]
      rate_max: [2.0, 2.0, 2.0]
      rate_p: [0.04215878, 0.05669629, 0.1003088]
      rate_i: [0.04178888, 0.05619881, 0.09942868]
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
    gain_table: tracklag12r
    position:
      pos_p: [1.138287, 1.138287, 10.42508]
      vel_ff: [1.0, 1.0, 1.0]
    velocity:
      vel_p: [11.63315, 11.63315, 29.44659]
      vel_i: [6.75105, 6.75105, 0.06825614]
      vel_d: [0.0, 0.0, 0.0]
      vel_imax: [2.0, 2.0, 4.0]
      filt_e_hz: [0.0, 0.0, 0.0]
      filt_d_hz: [5.0, 5.0, 5.0]
      accel_ff: [1.0, 1.0, 1.0]
    collective: {trim_rad: 0.1186795, per_accel: 0.0092}
