# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc-realistic-track_lag_judged_active_realistic-s0
# storage: sqlite:///results/tune22g9/gains_feso_smc_realistic.optuna.db
# trial: 381
# cost: 5.034145063984499
# cost_terms: {"activity": 0.27398602605564876, "att_max": 0.42259134876209536, "att_rms": 0.25667931533019744, "divergence": 0.0, "limit": 0.0, "pos_max": 3.5295583897581047, "pos_rms": 0.5513299840784528}
# raw_terms: {"activity": 1.3699301302782436, "activity_available": true, "att_max": 4.921097616040841, "att_rms": 1.2677434483620955, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.1764779194879052, "pos_rms": 0.055132998407845274}
# controller: feso_smc
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_realistic.yaml (sha1 ad348f6d4f0a)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 2000
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 0.33645215330523315, "attitude.epsilon": 1.8756312766122, "attitude.fuzzy": 0.6744751561672172, "attitude.k": 0.7447446036113887, "attitude.observer": 1.7828188450252798, "position.c.h": 2.333258115404683, "position.c.v": 0.2712236157425043, "position.epsilon.h": 0.26011935312750895, "position.epsilon.v": 3.0448632904668944, "position.fuzzy.h": 0.26939337525477924, "position.fuzzy.v": 0.6103701362031326, "position.k.h": 0.2651445039345494, "position.k.v": 1.1378006580961846, "position.observer.h": 1.1753095639352018, "position.observer.v": 0.5903957448836646, "velocity.c.h": 0.5741994253436534, "velocity.c.v": 0.8981349018836887, "velocity.epsilon.h": 3.777787479297466, "velocity.epsilon.v": 0.6421932631697332, "velocity.fuzzy.h": 1.5691267376342122, "velocity.fuzzy.v": 0.6609317998296039, "velocity.k.h": 3.928351183296048, "velocity.k.v": 3.4877270993163876, "velocity.observer.h": 1.571186724275856, "velocity.observer.v": 2.8260749954783964}
# base_gains: /work/main/feso_smc_controller_pkg/config/gains_track6r_feso_smc.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 2c0019b
# search_space_rule: per_axis_filter
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 2000
# trials_done: 572
# converged: True: best 5.03415 after 572 trials, 5.03415 after 382 (0.000 %)
# resumed: the 22 G study of tracklag9r (exported there at 172 trials) resumed 2026-12-25 from 06:24 UTC from a copy of its storage with the same definition (--trials 2000 --until-converged 0.01 --min-trials 400 --seed 0 --batch 4, --workers 1, nice 5-12; beside the stage-2 studies, load 2-5) to the stop rule
# shipped as gain set tracklag12r by `scripts/tune_study.py ship-cascade` from results/tune22g9/gains_feso_smc_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc
    gain_table: tracklag12r
    attitude:
      c: [6.421832, 6.421832, 6.421832]
      epsilon: [0.8152488, 0.8152488, 0.8152488]
      k: [2.849163, 2.849163, 2.849163]
      b0: [1.15, 0.32, 0.65]
      beta1: [129.0367, 129.0367, 129.0367]
      beta2: [392.4554, 555.0156, 555.0156]
      beta3: [1496.247, 2516.378, 2516.378]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [1.3926, 1.3926, 1.3926]
        delta_beta2_scale: [4.235492, 5.989889, 5.989889]
        delta_beta3_scale: [16.14793, 27.15748, 27.15748]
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
    controller_type: feso_smc
    gain_table: tracklag12r
    position:
      c: [0.6313477, 0.6313477, 0.295254]
      epsilon: [0.009242938, 0.009242938, 0.1022579]
      k: [0.2215391, 0.2215391, 0.356916]
      b0: [2.41, 0.79, 0.92]
      beta1: [6.160815, 6.160815, 4.451557]
      beta2: [1.265188, 1.265188, 0.6605455]
      beta3: [0.273874, 0.273874, 0.1033171]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.01289119, 0.01289119, 0.01329929]
        delta_beta2_scale: [0.002647342, 0.002647342, 0.001973418]
        delta_beta3_scale: [0.0005730676, 0.0005730676, 0.0003086659]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [0.2752734, 0.2752734, 0.2868562]
      epsilon: [0.1151689, 0.1151689, 0.01318911]
      k: [17.06513, 17.06513, 14.31201]
      b0: [7.21, 9.35, 1.27]
      beta1: [12.70506, 12.70506, 83.36023]
      beta2: [5.380621, 5.380621, 231.6309]
      beta3: [2.401967, 2.401967, 678.4424]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.1197193, 0.1197193, 0.1933903]
        delta_beta2_scale: [0.05070137, 0.05070137, 0.5373685]
        delta_beta3_scale: [0.02263363, 0.02263363, 1.573943]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
