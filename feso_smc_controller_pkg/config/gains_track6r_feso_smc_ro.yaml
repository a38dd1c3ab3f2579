# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc_ro-realistic-track_realistic-s0
# storage: sqlite:////work/wt22b/results/tune22/gains_feso_smc_ro_realistic.optuna.db
# trial: 786
# cost: 3.3741052839085026
# cost_terms: {"activity": 0.06626602413959694, "att_max": 1.559283219925387, "att_rms": 0.6087129015384318, "divergence": 0.0, "limit": 0.0, "pos_max": 0.9938420097025469, "pos_rms": 0.1460011286025404}
# raw_terms: {"activity": 1.3253204827919387, "activity_available": true, "att_max": 3.118566439850774, "att_rms": 0.6087129015384318, "diverged_runs": 0, "limit": 0.00023801023444008093, "pos_max": 0.049692100485127344, "pos_rms": 0.01460011286025404}
# controller: feso_smc_ro
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_realistic.yaml (sha1 e96730da277d)
# training_runs: ["train_helix_climb_ramp/s0", "train_helix_descend_gust/s0", "train_hover_payload_gust/s0"]
# trials: 800
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 0.8500700701236672, "attitude.epsilon": 0.6717718682605955, "attitude.fuzzy": 1.4821932724008036, "attitude.k": 1.601562840070782, "attitude.observer": 0.3096681908188105, "position.c.h": 1.6902480821527872, "position.c.v": 0.3217876261385339, "position.epsilon.h": 0.6554106763423126, "position.epsilon.v": 3.37999138923156, "position.fuzzy.h": 0.4917684649341478, "position.fuzzy.v": 1.9331114913412097, "position.k.h": 1.7172142715418546, "position.k.v": 0.3341722498517752, "position.observer.h": 2.821443343174559, "position.observer.v": 2.444064240124027, "velocity.c.h": 3.785929259493118, "velocity.c.v": 3.8543886520337542, "velocity.epsilon.h": 2.633516934119988, "velocity.epsilon.v": 1.261517521989299, "velocity.fuzzy.h": 0.34433270774665076, "velocity.fuzzy.v": 0.8986163258121472, "velocity.k.h": 0.34287497921548005, "velocity.k.v": 1.9481114443435013, "velocity.observer.h": 0.390814796436123, "velocity.observer.v": 1.1179619827345362}
# base_gains: /work/wt22b/feso_smc_controller_pkg/config/gains_optuna6r_feso_smc_ro.yaml
# cost_weights: {"activity_weight": 0.05, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 32507da-dirty
# search_space_rule: per_axis
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 120, at most 800
# trials_done: 800
# converged: False: best 3.37411 after 800 trials, 3.50156 after 534 (3.640 %)
# shipped as gain set track6r by `scripts/tune_study.py ship-cascade` from results/tune22/gains_feso_smc_ro_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_ro
    gain_table: track6r
    attitude:
      observer_order: reduced
      c: [14.01095, 14.01095, 14.01095]
      epsilon: [0.01025628, 0.01025628, 0.01025628]
      k: [13.21211, 13.21211, 13.21211]
      b0: [1.15, 0.32, 0.65]
      beta1: [2.7168, 2.7168, 2.7168]
      beta2: [0.1739719, 0.2460334, 0.2460334]
      beta3: [0.01396486, 0.02348601, 0.02348601]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.03661627, 0.03661627, 0.03661627]
        delta_beta2_scale: [0.002344745, 0.003315972, 0.003315972]
        delta_beta3_scale: [0.0001882145, 0.0003165379, 0.0003165379]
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
    controller_type: feso_smc_ro
    gain_table: track6r
    position:
      observer_order: reduced
      c: [1.081356, 1.081356, 0.2058675]
      epsilon: [0.007738381, 0.007738381, 0.03990729]
      k: [1.002359, 1.002359, 0.1950604]
      b0: [2.41, 0.79, 0.92]
      beta1: [4.42753, 4.42753, 3.835331]
      beta2: [0.6534339, 0.6534339, 0.4903252]
      beta3: [0.1016531, 0.1016531, 0.06607611]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.02509302, 0.02509302, 0.08544575]
        delta_beta2_scale: [0.003703336, 0.003703336, 0.01092375]
        delta_beta3_scale: [0.0005761186, 0.0005761186, 0.001472082]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      observer_order: reduced
      acceleration_filter_s: 0.02
      c: [4.001349, 4.001349, 4.073703]
      epsilon: [0.1221443, 0.1221443, 0.05851002]
      k: [0.9795102, 0.9795102, 5.565279]
      b0: [7.21, 9.35, 1.27]
      beta1: [5.957002, 5.957002, 17.04056]
      beta2: [1.182862, 1.182862, 9.679351]
      beta3: [0.2475822, 0.2475822, 5.795454]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.01267382, 0.01267382, 0.09461495]
        delta_beta2_scale: [0.002516599, 0.002516599, 0.05374303]
        delta_beta3_scale: [0.0005267436, 0.0005267436, 0.03217833]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
