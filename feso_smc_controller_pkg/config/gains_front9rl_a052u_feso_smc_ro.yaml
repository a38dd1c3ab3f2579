# front9rl_a052 with the attitude loop's input-lag model switched on (seventh session):
# attitude.input_lag_s = the design time constant of the chain between the attitude law's
# output and the moment (docs/control.md, "Input-lag model"), the sum of the nominal
# aircraft's lags (the realistic profile): command delay 0.005 s + swashplate servo 0.0133 s
# + rotor flapping 0.05 s = 0.068 s in roll and pitch; yaw (no flapping) 0.005 + tail servo
# 0.008 = 0.013 s. Nothing else changed, nothing tuned: the base of the stage-2 study
# train/track_lag_wind_attitude_ulag_realistic.yaml. front9rl_a052's own header follows.
# input_lag_s_design: [0.068, 0.068, 0.013]
# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc_ro-realistic-track_lag_judged_active_realistic-s0
# storage: sqlite:///results/front22h/late_feso_smc_ro.optuna.db
# trial: 953
# cost: 1.663377328050863
# cost_terms: {"activity": 0.22705775349467788, "att_max": 0.4348596873515344, "att_rms": 0.2540006522807904, "divergence": 0.0, "limit": 0.0, "pos_max": 0.6373097792464523, "pos_rms": 0.11014945567740786}
# raw_terms: {"activity": 1.1352887674733896, "activity_available": true, "att_max": 5.08989180334847, "att_rms": 1.1993733455292577, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.031865488962322615, "pos_rms": 0.011014945567740787}
# controller: feso_smc_ro
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_realistic.yaml (sha1 df23b5f84405), the text of commit 4435e36 (the study was made with it; read from a copy)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 1496
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.acceleration_filter": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 0.6809818070525064, "attitude.epsilon": 1.0800489260713912, "attitude.fuzzy": 0.423874773160381, "attitude.k": 0.5079625543592773, "attitude.observer": 3.947414106696375, "position.c.h": 1.499682045507406, "position.c.v": 1.2523073158490532, "position.epsilon.h": 0.40715856109862536, "position.epsilon.v": 0.27703277762533435, "position.fuzzy.h": 3.46815916467589, "position.fuzzy.v": 0.5719829338251593, "position.k.h": 1.5323768430958868, "position.k.v": 0.4098742423453293, "position.observer.h": 0.26300160576017023, "position.observer.v": 1.3325543390371157, "velocity.acceleration_filter": 2.349365478128815, "velocity.c.h": 0.3258690426228179, "velocity.c.v": 3.6240079965963163, "velocity.epsilon.h": 0.36296359328889455, "velocity.epsilon.v": 3.578613477726994, "velocity.fuzzy.h": 3.47841908169057, "velocity.fuzzy.v": 0.5028586063718328, "velocity.k.h": 1.0439467251570242, "velocity.k.v": 0.47701522113220496, "velocity.observer.h": 1.0447953193977073, "velocity.observer.v": 0.4414317724359637}
# base_gains: /work/wt22h/feso_smc_controller_pkg/config/gains_tracklag8r_feso_smc_ro.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 2a1e542
# search_space_rule: per_axis_filter
# exported: trial 953 (not the study's best: trial 1425, cost 1.60245) of the 1496 finished trials, written at 2026-12-25 04:31 UTC by --export-best without running a trial (0 asked but unfinished then: ignored)
# front_point: a front point, not the study's best (issue 22 H): trial 953, position cost 0.747459 (terms pos_rms + pos_max), activity 1.13529 rad/s, training cost 1.66338
# front_level: activity <= 0.52 x the training activity of smc's trial 477 (2.194 rad/s, study 'smc-realistic-track_lag_judged_active_realistic-s0' in results/front22h/late_smc.optuna.db) = 1.1411 rad/s; the least position cost of the 1496 finished, non-diverged trials of the 1496 there
# shipped as gain set front9rl_a052 by `scripts/tune_study.py ship-cascade` from results/front22h/expl/gains_front9rl_a052_feso_smc_ro.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_ro
    gain_table: front9rl_a052u
    attitude:
      observer_order: reduced
      input_lag_s: [0.068, 0.068, 0.013]
      c: [7.925682, 7.925682, 7.925682]
      epsilon: [0.009940679, 0.009940679, 0.009940679]
      k: [8.637827, 8.637827, 8.637827]
      b0: [1.15, 0.32, 0.65]
      beta1: [17.94357, 17.94357, 17.94357]
      beta2: [7.588957, 10.73241, 10.73241]
      beta3: [4.02338, 6.766491, 6.766491]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.1195763, 0.1195763, 0.1195763]
        delta_beta2_scale: [0.05057297, 0.07152103, 0.07152103]
        delta_beta3_scale: [0.02681187, 0.04509201, 0.04509201]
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
    gain_table: front9rl_a052u
    position:
      observer_order: reduced
      c: [2.278705, 2.278705, 0.3230846]
      epsilon: [0.03021521, 0.03021521, 0.02393383]
      k: [1.243835, 1.243835, 0.2641744]
      b0: [2.41, 0.79, 0.92]
      beta1: [0.8480084, 0.8480084, 13.01]
      beta2: [0.0239706, 0.0239706, 5.642002]
      beta3: [0.0007142275, 0.0007142275, 2.579097]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.05814279, 0.05814279, 0.06259695]
        delta_beta2_scale: [0.001643518, 0.001643518, 0.02714618]
        delta_beta3_scale: [4.89702e-05, 4.89702e-05, 0.01240919]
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
      acceleration_filter_s: 0.01432239
      jerk_feed_forward: true
      c: [0.8627158, 0.8627158, 13.87234]
      epsilon: [0.0969271, 0.0969271, 0.2221385]
      k: [0.7871072, 0.7871072, 11.87666]
      b0: [7.21, 9.35, 1.27]
      beta1: [31.26209, 31.26209, 3.180328]
      beta2: [32.57728, 32.57728, 0.3371495]
      beta3: [35.78412, 35.78412, 0.03767486]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.1203295, 0.1203295, 0.2473008]
        delta_beta2_scale: [0.1253918, 0.1253918, 0.02621656]
        delta_beta3_scale: [0.137735, 0.137735, 0.002929579]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
