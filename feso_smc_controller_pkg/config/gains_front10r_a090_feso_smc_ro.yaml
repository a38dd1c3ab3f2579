# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc_ro-realistic-track_lag_judged_active_measured_realistic-s0
# storage: sqlite:///results/front22h/f_gains_feso_smc_ro_realistic.optuna.db
# trial: 250
# cost: 1.6969094341245996
# cost_terms: {"activity": 0.28695814010818915, "att_max": 0.39521750255522253, "att_rms": 0.19718334673806837, "divergence": 0.0, "limit": 0.0, "pos_max": 0.7117002716112009, "pos_rms": 0.1058501731119184}
# raw_terms: {"activity": 1.4347907005409457, "activity_available": true, "att_max": 4.970087046642669, "att_rms": 1.3374652094181714, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.03558501358056005, "pos_rms": 0.010585017311191842}
# controller: feso_smc_ro
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_measured_realistic.yaml (sha1 2b8b3c63aa10)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 256
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.acceleration_filter": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 0.9658117441627138, "attitude.epsilon": 1.0406771978189613, "attitude.fuzzy": 1.4295957111781834, "attitude.k": 0.5169084108335132, "attitude.observer": 3.841350194160366, "position.c.h": 1.7303888258516837, "position.c.v": 0.3564665912700345, "position.epsilon.h": 2.304455006286675, "position.epsilon.v": 1.2887419705118655, "position.fuzzy.h": 1.138391143891148, "position.fuzzy.v": 1.5460644968069182, "position.k.h": 0.5432159913991872, "position.k.v": 3.769114983963152, "position.observer.h": 0.2664473876570595, "position.observer.v": 0.8590951553983895, "velocity.acceleration_filter": 1.1883441346581747, "velocity.c.h": 1.1813649441928769, "velocity.c.v": 0.42309398213866245, "velocity.epsilon.h": 0.721769158742335, "velocity.epsilon.v": 3.9047371662186436, "velocity.fuzzy.h": 3.4312924663342694, "velocity.fuzzy.v": 3.734442298553309, "velocity.k.h": 1.5320925333665154, "velocity.k.v": 1.0130638303468757, "velocity.observer.h": 2.0377768165508003, "velocity.observer.v": 1.613701585063263}
# base_gains: /work/wt22h/feso_smc_controller_pkg/config/gains_tracklag8rm_feso_smc_ro.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 41b4792-dirty
# search_space_rule: per_axis_filter
# exported: trial 250 (the study's best) of the 256 finished trials, written at 2026-12-25 03:45 UTC by --export-best without running a trial (0 asked but unfinished then: ignored)
# front_point: a front point, not the study's best (issue 22 H): trial 250, position cost 0.81755 (terms pos_rms + pos_max), activity 1.43479 rad/s, training cost 1.69691
# front_level: activity <= 0.9 x the training activity of smc's trial 241 (1.601 rad/s, study 'smc-realistic-track_lag_judged_active_measured_realistic-s0' in results/front22h/f_gains_smc_realistic.optuna.db) = 1.44115 rad/s; the least position cost of the 256 finished, non-diverged trials of the 256 there
# shipped as gain set front10r_a090 by `scripts/tune_study.py ship-cascade` from results/front22h/exp10/gains_front10r_a090_feso_smc_ro.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_ro
    gain_table: front10r_a090
    attitude:
      observer_order: reduced
      c: [11.24071, 11.24071, 11.24071]
      epsilon: [0.009578304, 0.009578304, 0.009578304]
      k: [8.78995, 8.78995, 8.78995]
      b0: [1.15, 0.32, 0.65]
      beta1: [17.46145, 17.46145, 17.46145]
      beta2: [7.186617, 10.16341, 10.16341]
      beta3: [3.707701, 6.235584, 6.235584]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.392457, 0.392457, 0.392457]
        delta_beta2_scale: [0.1615237, 0.2284292, 0.2284292]
        delta_beta3_scale: [0.08333289, 0.1401486, 0.1401486]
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
    gain_table: front10r_a090
    position:
      observer_order: reduced
      c: [2.629255, 2.629255, 0.09196535]
      epsilon: [0.1710134, 0.1710134, 0.1113389]
      k: [0.4409299, 0.4409299, 2.42929]
      b0: [2.41, 0.79, 0.92]
      beta1: [0.8591188, 0.8591188, 8.38752]
      beta2: [0.02460283, 0.02460283, 2.345017]
      beta3: [0.0007426698, 0.0007426698, 0.6910934]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.01933487, 0.01933487, 0.1090822]
        delta_beta2_scale: [0.000553698, 0.000553698, 0.03049762]
        delta_beta3_scale: [1.671412e-05, 1.671412e-05, 0.008987873]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      acceleration_source: measured
      observer_order: reduced
      acceleration_filter_s: 0.007244479
      jerk_feed_forward: true
      c: [3.127582, 3.127582, 1.619561]
      epsilon: [0.1927438, 0.1927438, 0.2423822]
      k: [1.155156, 1.155156, 25.22312]
      b0: [7.21, 9.35, 1.27]
      beta1: [60.97383, 60.97383, 11.62603]
      beta2: [123.9269, 123.9269, 4.505487]
      beta3: [265.5013, 265.5013, 1.840478]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.231512, 0.231512, 6.713747]
        delta_beta2_scale: [0.4705393, 0.4705393, 2.601806]
        delta_beta3_scale: [1.008083, 1.008083, 1.06283]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
