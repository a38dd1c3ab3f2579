# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc_gyro-realistic-track_lag_judged_active_realistic-s0
# storage: sqlite:///results/tune22g/gains_feso_smc_gyro_realistic.optuna.db
# trial: 50
# cost: 2.289438400971734
# cost_terms: {"activity": 0.17324386511496825, "att_max": 0.4757977729309819, "att_rms": 0.28207169420680595, "divergence": 0.0, "limit": 0.0, "pos_max": 1.1196682178998492, "pos_rms": 0.23865685081912866}
# raw_terms: {"activity": 0.8662193255748414, "activity_available": true, "att_max": 4.082686450290877, "att_rms": 0.9775895566798922, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.055983410894992466, "pos_rms": 0.02386568508191287}
# controller: feso_smc_gyro
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_realistic.yaml (sha1 ad348f6d4f0a)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 800
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 1.3511845174393167, "attitude.epsilon": 1.137886586993313, "attitude.fuzzy": 1.5978366398190282, "attitude.k": 0.7805117394417836, "attitude.observer": 0.7410388604914404, "position.c.h": 1.2446378907312048, "position.c.v": 0.848432495026124, "position.epsilon.h": 1.5700207066299507, "position.epsilon.v": 0.28205850272547545, "position.fuzzy.h": 3.5433827522307806, "position.fuzzy.v": 0.8590357272324382, "position.k.h": 1.4321388571962486, "position.k.v": 1.6331545864008146, "position.observer.h": 0.7518930672933843, "position.observer.v": 0.724485636375885, "velocity.c.h": 2.6530399013320354, "velocity.c.v": 1.8349531006041582, "velocity.epsilon.h": 0.6513729763586218, "velocity.epsilon.v": 0.7735802840483817, "velocity.fuzzy.h": 0.4293144534726844, "velocity.fuzzy.v": 3.8818929481914326, "velocity.k.h": 0.6970882001950534, "velocity.k.v": 1.8218963071760879, "velocity.observer.h": 1.1458530204857176, "velocity.observer.v": 0.7611392610341573}
# base_gains: /work/wt22g/feso_smc_controller_pkg/config/gains_tracklag6r_feso_smc_gyro.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 61868b4
# search_space_rule: per_axis_filter
# exported: best of the 92 finished trials, written at 2026-12-25 01:49 UTC by --export-best without running a trial (4 asked but unfinished then: ignored)
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 800
# trials_done: 92
# converged: False: best 2.28944 after 92 trials, 2.28944 after 62 (0.000 %; fewer than the rule's 400 trials)
# cut: started 2026-12-25 00:55-00:57 UTC (nice 5, --workers 2, beside the smc and feso_smc_ro studies), stopped by hand at 01:20-01:29, resumed at 01:34 (the same command: its trials are the uninterrupted study's) and stopped by hand at 01:49 UTC, the session's deadline for studies (the verdict's campaigns had to run), far below the 400-trial minimum of the stop rule above (load average 30-55 on this 2-core machine from three sessions' studies, campaigns and builds: 15-60 s a trial); its converged line judges the trials done; exported with --export-best (docs/results.md, issue 22 G)
# shipped as gain set tracklag9r by `scripts/tune_study.py ship-cascade` from results/tune22g/gains_feso_smc_gyro_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_gyro
    gain_table: tracklag9r
    attitude:
      c: [10.99547, 10.99547, 10.99547]
      epsilon: [0.0153874, 0.0153874, 0.0153874]
      k: [12.83592, 12.83592, 12.83592]
      b0: [1.15, 0.32, 0.65]
      beta1: [3.64585, 3.64585, 3.64585]
      beta2: [0.3133008, 0.4430741, 0.4430741]
      beta3: [0.03374895, 0.05675874, 0.05675874]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.02464901, 0.02464901, 0.02464901]
        delta_beta2_scale: [0.002118179, 0.002995555, 0.002995555]
        delta_beta3_scale: [0.0002281712, 0.0003837369, 0.0003837369]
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
      c: [3.355154, 3.355154, 0.1212761]
      epsilon: [0.004824391, 0.004824391, 0.006185628]
      k: [0.3281307, 0.3281307, 0.9678603]
      b0: [2.41, 0.79, 0.92]
      beta1: [0.7771311, 0.7771311, 0.09497999]
      beta2: [0.02013108, 0.02013108, 0.0003007065]
      beta3: [0.0005496913, 0.0005496913, 1.003534e-06]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.03774287, 0.03774287, 0.0004656154]
        delta_beta2_scale: [0.0009777047, 0.0009777047, 1.474138e-06]
        delta_beta3_scale: [2.669681e-05, 2.669681e-05, 4.919575e-09]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [2.523409, 2.523409, 21.81899]
      epsilon: [0.3967263, 0.3967263, 0.02409058]
      k: [24.24485, 24.24485, 22.13201]
      b0: [7.21, 9.35, 1.27]
      beta1: [20.21579, 20.21579, 57.01548]
      beta2: [13.62261, 13.62261, 108.3588]
      beta3: [9.676281, 9.676281, 217.0774]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.5827059, 0.5827059, 1.024479]
        delta_beta2_scale: [0.3926623, 0.3926623, 1.947038]
        delta_beta3_scale: [0.278912, 0.278912, 3.900538]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
