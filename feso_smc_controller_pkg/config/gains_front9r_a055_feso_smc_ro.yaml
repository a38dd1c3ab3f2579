# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc_ro-realistic-track_lag_judged_active_realistic-s0
# storage: sqlite:///results/front22h/gains_feso_smc_ro_realistic.optuna.db
# trial: 574
# cost: 1.8522455711942216
# cost_terms: {"activity": 0.24124059126375536, "att_max": 0.4267175424510126, "att_rms": 0.24652409078068196, "divergence": 0.0, "limit": 0.0, "pos_max": 0.8187607906733279, "pos_rms": 0.11900255602544377}
# raw_terms: {"activity": 1.2062029563187766, "activity_available": true, "att_max": 5.722852132892388, "att_rms": 1.3436495629001706, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.04093803953366639, "pos_rms": 0.011900255602544376}
# controller: feso_smc_ro
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_realistic.yaml (sha1 df23b5f84405), the text of commit 4435e36 (the study was made with it; read from a copy)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 732
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.acceleration_filter": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 0.7839804509492595, "attitude.epsilon": 1.145949882977639, "attitude.fuzzy": 0.5273706670083308, "attitude.k": 0.5327706051401548, "attitude.observer": 3.287327043416361, "position.c.h": 1.319913909951697, "position.c.v": 1.1542230778756621, "position.epsilon.h": 0.4840074709232584, "position.epsilon.v": 0.267695453293117, "position.fuzzy.h": 3.580222920264591, "position.fuzzy.v": 0.6166136208280428, "position.k.h": 1.3064247162687, "position.k.v": 0.3424246415718139, "position.observer.h": 0.25005933398220986, "position.observer.v": 1.5400717124704455, "velocity.acceleration_filter": 1.7579648928504976, "velocity.c.h": 0.42495826533849096, "velocity.c.v": 3.1405178418638466, "velocity.epsilon.h": 0.37294970978676484, "velocity.epsilon.v": 3.4696191567313135, "velocity.fuzzy.h": 2.5714700064333815, "velocity.fuzzy.v": 0.4522382312592192, "velocity.k.h": 1.4174296292949138, "velocity.k.v": 0.4957198730133863, "velocity.observer.h": 0.7985779054993899, "velocity.observer.v": 0.35535897754779117}
# base_gains: /work/wt22h/feso_smc_controller_pkg/config/gains_tracklag8r_feso_smc_ro.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: afb797f-dirty
# search_space_rule: per_axis_filter
# exported: trial 574 (not the study's best: trial 672, cost 1.64387) of the 728 finished trials, written at 2026-12-25 03:41 UTC by --export-best without running a trial (4 asked but unfinished then: ignored)
# front_point: a front point, not the study's best (issue 22 H): trial 574, position cost 0.937763 (terms pos_rms + pos_max), activity 1.2062 rad/s, training cost 1.85225
# front_level: activity <= 0.55 x the training activity of smc's trial 477 (2.194 rad/s, study 'smc-realistic-track_lag_judged_active_realistic-s0' in results/front22h/gains_smc_realistic.optuna.db) = 1.20693 rad/s; the least position cost of the 728 finished, non-diverged trials of the 732 there
# shipped as gain set front9r_a055 by `scripts/tune_study.py ship-cascade` from results/front22h/exp/gains_front9r_a055_feso_smc_ro.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_ro
    gain_table: front9r_a055
    attitude:
      observer_order: reduced
      c: [9.124443, 9.124443, 9.124443]
      epsilon: [0.01054723, 0.01054723, 0.01054723]
      k: [9.059684, 9.059684, 9.059684]
      b0: [1.15, 0.32, 0.65]
      beta1: [14.94305, 14.94305, 14.94305]
      beta2: [5.263111, 7.443163, 7.443163]
      beta3: [2.323709, 3.907997, 3.907997]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.123895, 0.123895, 0.123895]
        delta_beta2_scale: [0.04363723, 0.06171239, 0.06171239]
        delta_beta3_scale: [0.01926621, 0.03240175, 0.03240175]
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
    gain_table: front9r_a055
    position:
      observer_order: reduced
      c: [2.005555, 2.005555, 0.2977797]
      epsilon: [0.03591816, 0.03591816, 0.02312715]
      k: [1.060429, 1.060429, 0.2207014]
      b0: [2.41, 0.79, 0.92]
      beta1: [0.8062781, 0.8062781, 15.03603]
      beta2: [0.02166947, 0.02166947, 7.536077]
      beta3: [0.00061389, 0.00061389, 3.9814]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.05706786, 0.05706786, 0.07799003]
        delta_beta2_scale: [0.001533751, 0.001533751, 0.03908867]
        delta_beta3_scale: [4.345073e-05, 4.345073e-05, 0.02065102]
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
      acceleration_filter_s: 0.01071705
      jerk_feed_forward: true
      c: [1.125048, 1.125048, 12.02159]
      epsilon: [0.09959383, 0.09959383, 0.2153728]
      k: [1.068703, 1.068703, 12.34236]
      b0: [7.21, 9.35, 1.27]
      beta1: [23.89484, 23.89484, 2.56021]
      beta2: [19.03211, 19.03211, 0.2184892]
      beta3: [15.97896, 15.97896, 0.01965454]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.06799201, 0.06799201, 0.1790402]
        delta_beta2_scale: [0.05415529, 0.05415529, 0.01527934]
        delta_beta3_scale: [0.04546763, 0.04546763, 0.001374478]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
