# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc_ro-realistic_ap-track_realistic_ap-s0
# storage: sqlite:///results/tune26e/gains_feso_smc_ro_realistic_ap.optuna.db
# trial: 541
# cost: 16.178111804439155
# cost_terms: {"activity": 0.08568165318801847, "att_max": 9.231363130789584, "att_rms": 3.7231012317850665, "divergence": 0.0, "limit": 0.0, "pos_max": 2.7877419638071523, "pos_rms": 0.35022382486933296}
# raw_terms: {"activity": 1.7136330637603694, "activity_available": true, "att_max": 18.462726261579167, "att_rms": 3.7231012317850665, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.1393870981903576, "pos_rms": 0.0350223824869333}
# controller: feso_smc_ro
# profile: realistic_ap
# training_set: heli_sim_pkg/campaigns/train/track_realistic_ap.yaml (sha1 3956e950555f)
# training_runs: ["train_helix_climb_ramp_ap/s0", "train_helix_descend_gust_ap/s0", "train_hover_payload_gust_ap/s0"]
# trials: 800
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 0.2670288525024464, "attitude.epsilon": 0.6000748877725587, "attitude.fuzzy": 2.9883522884284646, "attitude.k": 2.320038176877159, "attitude.observer": 0.3173827210736338, "position.c.h": 0.2504342793337741, "position.c.v": 0.9466577256461418, "position.epsilon.h": 2.395875989926867, "position.epsilon.v": 0.26837782921791414, "position.fuzzy.h": 2.6344887783152324, "position.fuzzy.v": 0.5163526536476949, "position.k.h": 0.45341515923556264, "position.k.v": 3.5318484308573717, "position.observer.h": 0.26583542448772723, "position.observer.v": 0.3871133238007861, "velocity.c.h": 3.9877331819054938, "velocity.c.v": 2.6525571059119866, "velocity.epsilon.h": 0.2696415220309723, "velocity.epsilon.v": 0.45456449465964116, "velocity.fuzzy.h": 3.569251033406026, "velocity.fuzzy.v": 2.300525008522351, "velocity.k.h": 0.3957595588219346, "velocity.k.v": 0.27791003240454015, "velocity.observer.h": 3.6986020960256902, "velocity.observer.v": 2.4411591382889064}
# base_gains: /work/main/feso_smc_controller_pkg/config/gains_track6rap_feso_smc_ro.yaml
# cost_weights: {"activity_weight": 0.05, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 655efea-dirty
# search_space_rule: per_axis
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 800
# trials_done: 668
# converged: True: best 16.1781 after 668 trials, 16.3304 after 446 (0.932 %)
# picked by `scripts/tune_study.py pick` (the lowest training cost on heli_sim_pkg/campaigns/train/track_realistic_ap.yaml, profile realistic_ap, of: results/tune26e/gains_feso_smc_ro_realistic_ap.yaml: 16.1781; feso_smc_controller_pkg/config/gains_trackap6r_feso_smc_ro.yaml: 24.7371): results/tune26e/gains_feso_smc_ro_realistic_ap.yaml
# shipped as gain set trackap7r by `scripts/tune_study.py ship-cascade` from results/tune26e/pick/gains_feso_smc_ro.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_ro
    gain_table: trackap7r
    attitude:
      observer_order: reduced
      c: [3.741328, 3.741328, 3.741328]
      epsilon: [0.006154536, 0.006154536, 0.006154536]
      k: [30.6526, 30.6526, 30.6526]
      b0: [1.15, 0.32, 0.65]
      beta1: [0.8622654, 0.8622654, 0.8622654]
      beta2: [0.0175245, 0.02478339, 0.02478339]
      beta3: [0.000446464, 0.0007508602, 0.0007508602]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.03472875, 0.03472875, 0.03472875]
        delta_beta2_scale: [0.0007058201, 0.0009981808, 0.0009981808]
        delta_beta3_scale: [1.798186e-05, 3.024177e-05, 3.024177e-05]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      u_min: [-470.9343560998579, -289.6666983268665, -125.04862818607972]
      u_max: [465.6714274293779, 289.6666983268665, 53.856949640448036]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
      output_to_blade_pitch: [0.0003203055173005299, 0.0005178365371870832, 0.003912678455887725]
      trim_rad: [0.0008428725451569419, 0.0, 0.13927507344198878]
position_controller:
  ros__parameters:
    controller_type: feso_smc_ro
    gain_table: trackap7r
    position:
      observer_order: reduced
      c: [0.2708086, 0.2708086, 0.1948861]
      epsilon: [0.0185402, 0.0185402, 0.01071023]
      k: [0.4544848, 0.4544848, 0.6889238]
      b0: [2.41, 0.79, 0.92]
      beta1: [1.176994, 1.176994, 1.484708]
      beta2: [0.04617718, 0.04617718, 0.07347853]
      beta3: [0.001909674, 0.001909674, 0.003833177]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.01757366, 0.01757366, 0.01707949]
        delta_beta2_scale: [0.0006894697, 0.0006894697, 0.0008452677]
        delta_beta3_scale: [2.851326e-05, 2.851326e-05, 4.409535e-05]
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
      c: [15.95631, 15.95631, 10.80573]
      epsilon: [0.03293517, 0.03293517, 0.02659658]
      k: [0.3876505, 0.3876505, 1.546647]
      b0: [7.21, 9.35, 1.27]
      beta1: [22.03258, 22.03258, 41.59872]
      beta2: [16.18115, 16.18115, 57.68175]
      beta3: [12.52657, 12.52657, 84.30935]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.1673101, 0.1673101, 0.5313525]
        delta_beta2_scale: [0.1228758, 0.1228758, 0.7367859]
        delta_beta3_scale: [0.09512379, 0.09512379, 1.076908]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.09645602475988953, output_to_blade_pitch: 0.009236861382093987}
