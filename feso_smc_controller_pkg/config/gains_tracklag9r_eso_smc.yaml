# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: eso_smc-realistic-track_lag_judged_active_realistic-s0
# storage: sqlite:///results/tune22g/gains_eso_smc_realistic.optuna.db
# trial: 106
# cost: 4.429233834515999
# cost_terms: {"activity": 0.22503763820388742, "att_max": 0.4554390245292258, "att_rms": 0.22482540330225145, "divergence": 0.0, "limit": 0.0, "pos_max": 3.116109444811611, "pos_rms": 0.4078223236690242}
# raw_terms: {"activity": 1.125188191019437, "activity_available": true, "att_max": 4.1795538620576265, "att_rms": 0.9305292882344822, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.15580547224058056, "pos_rms": 0.04078223236690243}
# controller: eso_smc
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_realistic.yaml (sha1 ad348f6d4f0a)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 800
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 1.6977825187605209, "attitude.epsilon": 0.2667802890569062, "attitude.k": 1.8611096352701864, "attitude.observer": 1.3126598560067457, "position.c.h": 2.484797883635904, "position.c.v": 1.080731027283871, "position.epsilon.h": 0.5929131471553741, "position.epsilon.v": 1.0490114014054719, "position.k.h": 2.9225829914279533, "position.k.v": 2.1348441672036724, "position.observer.h": 0.8266649581810431, "position.observer.v": 0.37076933202539375, "velocity.c.h": 1.0670312934341646, "velocity.c.v": 2.892674718821802, "velocity.epsilon.h": 0.2721838474085603, "velocity.epsilon.v": 0.5947240812865044, "velocity.k.h": 1.1370261243873505, "velocity.k.v": 0.5798758070804338, "velocity.observer.h": 0.2883741790058042, "velocity.observer.v": 3.7042634549288107}
# base_gains: /work/wt22g/feso_smc_controller_pkg/config/gains_track6r_eso_smc.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 90683a7-dirty
# search_space_rule: per_axis_filter
# exported: best of the 108 finished trials, written at 2026-12-25 01:30 UTC by --export-best without running a trial (4 asked but unfinished then: ignored)
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 800
# trials_done: 108
# converged: False: best 4.42923 after 108 trials, 5.39278 after 72 (17.867 %; fewer than the rule's 400 trials)
# cut: started 2026-12-25 00:55-00:57 UTC (nice 5, --workers 2, beside the smc and feso_smc_ro studies) and stopped by hand at 01:29 UTC, the session's deadline for studies (the verdict's campaigns had to start), far below the 400-trial minimum of the stop rule above (load average 30-53 on this 2-core machine from three sessions' studies, campaigns and builds: 15-60 s a trial); its converged line judges the trials done; exported with --export-best (docs/results.md, issue 22 G)
# shipped as gain set tracklag9r by `scripts/tune_study.py ship-cascade` from results/tune22g/gains_eso_smc_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: eso_smc
    gain_table: tracklag9r
    attitude:
      c: [4.387303, 4.387303, 4.387303]
      epsilon: [0.639499, 0.639499, 0.639499]
      k: [11.27689, 11.27689, 11.27689]
      b0: [1.15, 0.32, 0.65]
      beta1: [125.9406, 125.9406, 125.9406]
      beta2: [373.848, 528.7007, 528.7007]
      beta3: [1391.107, 2339.553, 2339.553]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [1.259406, 1.259406, 1.259406]
        delta_beta2_scale: [3.73848, 5.287007, 5.287007]
        delta_beta3_scale: [13.91107, 23.39553, 23.39553]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      u_min: [-58.477, -144.58, -138.94]
      u_max: [50.382, 144.58, 50.005]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
      output_to_blade_pitch: [0.002755872, 0.001037505, 0.003704741]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: eso_smc
    gain_table: tracklag9r
    position:
      c: [0.9713368, 0.9713368, 0.9335462]
      epsilon: [0.012724, 0.012724, 0.003400142]
      k: [14.09376, 14.09376, 11.37277]
      b0: [2.41, 0.79, 0.92]
      beta1: [8.144115, 8.144115, 4.144986]
      beta2: [2.210887, 2.210887, 0.572697]
      beta3: [0.6326563, 0.6326563, 0.08340756]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.08144115, 0.08144115, 0.04144986]
        delta_beta2_scale: [0.02210887, 0.02210887, 0.00572697]
        delta_beta3_scale: [0.006326563, 0.006326563, 0.0008340756]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [1.220033, 1.220033, 2.075212]
      epsilon: [0.01331404, 0.01331404, 0.006199261]
      k: [14.1906, 14.1906, 16.68904]
      b0: [7.21, 9.35, 1.27]
      beta1: [1.541915, 1.541915, 127.6751]
      beta2: [0.07925001, 0.07925001, 543.3642]
      beta3: [0.004293557, 0.004293557, 2437.558]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.01541915, 0.01541915, 1.276751]
        delta_beta2_scale: [0.0007925001, 0.0007925001, 5.433642]
        delta_beta3_scale: [4.293557e-05, 4.293557e-05, 24.37558]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
