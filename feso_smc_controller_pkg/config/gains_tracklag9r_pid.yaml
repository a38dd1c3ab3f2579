# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: pid-realistic-track_lag_judged_active_realistic-s0
# storage: sqlite:///results/tune22g/gains_pid_realistic.optuna.db
# trial: 0
# cost: 2.426627758515628
# cost_terms: {"activity": 0.09236211494658544, "att_max": 0.4725320593971537, "att_rms": 0.1820551751862976, "divergence": 0.0, "limit": 0.0, "pos_max": 1.4660686505846416, "pos_rms": 0.21360975840094915}
# raw_terms: {"activity": 0.46181057473292714, "activity_available": true, "att_max": 3.7879746989567016, "att_rms": 0.7740597543248431, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.07330343252923208, "pos_rms": 0.021360975840094915}
# controller: pid
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_realistic.yaml (sha1 ad348f6d4f0a)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 800
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.angle_p": [0.25, 4.0], "attitude.rate_i": [0.25, 4.0], "attitude.rate_p": [0.25, 4.0], "position.pos_p.h": [0.25, 4.0], "position.pos_p.v": [0.25, 4.0], "velocity.vel_i.h": [0.25, 4.0], "velocity.vel_i.v": [0.25, 4.0], "velocity.vel_p.h": [0.25, 4.0], "velocity.vel_p.v": [0.25, 4.0]}
# multipliers: {"attitude.angle_p": 1.0, "attitude.rate_i": 1.0, "attitude.rate_p": 1.0, "position.pos_p.h": 1.0, "position.pos_p.v": 1.0, "velocity.vel_i.h": 1.0, "velocity.vel_i.v": 1.0, "velocity.vel_p.h": 1.0, "velocity.vel_p.v": 1.0}
# base_gains: /work/wt22g/feso_smc_controller_pkg/config/gains_tracklag6r_pid.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 61868b4
# search_space_rule: per_axis_filter
# exported: best of the 24 finished trials, written at 2026-12-25 01:49 UTC by --export-best without running a trial (4 asked but unfinished then: ignored)
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 800
# trials_done: 24
# converged: False: best 2.42663 after 24 trials, 2.42663 after 16 (0.000 %; fewer than the rule's 400 trials)
# cut: started 2026-12-25 00:55-00:57 UTC (nice 5, --workers 2, beside the smc and feso_smc_ro studies), stopped by hand at 01:20-01:29, resumed at 01:34 (the same command: its trials are the uninterrupted study's) and stopped by hand at 01:49 UTC, the session's deadline for studies (the verdict's campaigns had to run), far below the 400-trial minimum of the stop rule above (load average 30-55 on this 2-core machine from three sessions' studies, campaigns and builds: 15-60 s a trial); its converged line judges the trials done; exported with --export-best (docs/results.md, issue 22 G)
# shipped as gain set tracklag9r by `scripts/tune_study.py ship-cascade` from results/tune22g/gains_pid_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: pid
    gain_table: tracklag9r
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
    gain_table: tracklag9r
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
