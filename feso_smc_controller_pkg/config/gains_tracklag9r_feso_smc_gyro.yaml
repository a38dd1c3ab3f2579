# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc_gyro-realistic-track_lag_judged_active_realistic-s0
# storage: sqlite:///results/tune22g/gains_feso_smc_gyro_realistic.optuna.db
# trial: 0
# cost: 2.8079378010407114
# cost_terms: {"activity": 0.2130299951720642, "att_max": 0.46037957448850675, "att_rms": 0.2695780238993389, "divergence": 0.0, "limit": 0.0, "pos_max": 1.5727910375045595, "pos_rms": 0.2921591699762419}
# raw_terms: {"activity": 1.065149975860321, "activity_available": true, "att_max": 3.6376966882409345, "att_rms": 0.7799049870894659, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.07863955187522798, "pos_rms": 0.02921591699762419}
# controller: feso_smc_gyro
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_realistic.yaml (sha1 ad348f6d4f0a)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 800
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 1.0, "attitude.epsilon": 1.0, "attitude.fuzzy": 1.0, "attitude.k": 1.0, "attitude.observer": 1.0, "position.c.h": 1.0, "position.c.v": 1.0, "position.epsilon.h": 1.0, "position.epsilon.v": 1.0, "position.fuzzy.h": 1.0, "position.fuzzy.v": 1.0, "position.k.h": 1.0, "position.k.v": 1.0, "position.observer.h": 1.0, "position.observer.v": 1.0, "velocity.c.h": 1.0, "velocity.c.v": 1.0, "velocity.epsilon.h": 1.0, "velocity.epsilon.v": 1.0, "velocity.fuzzy.h": 1.0, "velocity.fuzzy.v": 1.0, "velocity.k.h": 1.0, "velocity.k.v": 1.0, "velocity.observer.h": 1.0, "velocity.observer.v": 1.0}
# base_gains: /work/wt22g/feso_smc_controller_pkg/config/gains_tracklag6r_feso_smc_gyro.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: bd1ba64-dirty
# search_space_rule: per_axis_filter
# exported: best of the 20 finished trials, written at 2026-12-25 01:22 UTC by --export-best without running a trial (4 asked but unfinished then: ignored)
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 800
# trials_done: 20
# converged: False: best 2.80794 after 20 trials, 2.80794 after 14 (0.000 %; fewer than the rule's 400 trials)
# cut: started 2026-12-25 00:55-00:57 UTC (nice 5, --workers 2, beside the smc and feso_smc_ro studies) and stopped by hand at 01:20 UTC, before the session's deadline for studies (01:30), as no trial had beaten trial 0 (its base) and the CPU was wanted for the eso_smc and feso_smc studies and the verdict's campaigns; far below the 400-trial minimum of the stop rule above (load average 30-53 on this 2-core machine from three sessions' studies, campaigns and builds: 15-60 s a trial); its converged line judges the trials done; exported with --export-best (docs/results.md, issue 22 G)
# shipped as gain set tracklag9r by `scripts/tune_study.py ship-cascade` from results/tune22g/gains_feso_smc_gyro_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_gyro
    gain_table: tracklag9r
    attitude:
      c: [8.137649, 8.137649, 8.137649]
      epsilon: [0.01352279, 0.01352279, 0.01352279]
      k: [16.44552, 16.44552, 16.44552]
      b0: [1.15, 0.32, 0.65]
      beta1: [4.919918, 4.919918, 4.919918]
      beta2: [0.5705314, 0.806853, 0.806853]
      beta3: [0.0829349, 0.1394793, 0.1394793]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.02081738, 0.02081738, 0.02081738]
        delta_beta2_scale: [0.00241406, 0.003413996, 0.003413996]
        delta_beta3_scale: [0.000350918, 0.0005901716, 0.0005901716]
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
    controller_type: feso_smc_gyro
    gain_table: tracklag9r
    position:
      c: [2.695687, 2.695687, 0.1429414]
      epsilon: [0.00307282, 0.00307282, 0.0219303]
      k: [0.2291193, 0.2291193, 0.5926324]
      b0: [2.41, 0.79, 0.92]
      beta1: [1.033566, 1.033566, 0.1310999]
      beta2: [0.0356086, 0.0356086, 0.0005729058]
      beta3: [0.001293155, 0.001293155, 2.639021e-06]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.01416644, 0.01416644, 0.0007481459]
        delta_beta2_scale: [0.0004880648, 0.0004880648, 3.269394e-06]
        delta_beta3_scale: [1.772446e-05, 1.772446e-05, 1.506007e-08]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [0.9511387, 0.9511387, 11.89076]
      epsilon: [0.6090617, 0.6090617, 0.03114167]
      k: [34.78018, 34.78018, 12.14779]
      b0: [7.21, 9.35, 1.27]
      beta1: [17.64257, 17.64257, 74.90808]
      beta2: [10.37534, 10.37534, 187.0406]
      beta3: [6.43164, 6.43164, 492.2913]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [1.184527, 1.184527, 0.3467332]
        delta_beta2_scale: [0.6966038, 0.6966038, 0.86577]
        delta_beta3_scale: [0.4318222, 0.4318222, 2.278708]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
