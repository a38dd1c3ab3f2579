# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc_gyro-realistic_ap-track_realistic_ap-s0
# storage: sqlite:///results/tune26/gains_feso_smc_gyro_realistic_ap.optuna.db
# trial: 314
# cost: 15.710834852462405
# cost_terms: {"activity": 0.1003614090131659, "att_max": 9.06633126212355, "att_rms": 3.4060810211659143, "divergence": 0.0, "limit": 0.0, "pos_max": 2.7209306242249425, "pos_rms": 0.41713053593483235}
# raw_terms: {"activity": 2.0072281802633176, "activity_available": true, "att_max": 18.1326625242471, "att_rms": 3.4060810211659143, "diverged_runs": 0, "limit": 0.001547066523860526, "pos_max": 0.13604653121124713, "pos_rms": 0.041713053593483235}
# controller: feso_smc_gyro
# profile: realistic_ap
# training_set: heli_sim_pkg/campaigns/train/track_realistic_ap.yaml (sha1 3956e950555f)
# training_runs: ["train_helix_climb_ramp_ap/s0", "train_helix_descend_gust_ap/s0", "train_hover_payload_gust_ap/s0"]
# trials: 800
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 1.3152044974908759, "attitude.epsilon": 2.8500711336807156, "attitude.fuzzy": 0.3120745630425014, "attitude.k": 1.2201830268805522, "attitude.observer": 0.3770861959695021, "position.c.h": 3.7587318287195584, "position.c.v": 0.820003144066716, "position.epsilon.h": 2.9348526244144937, "position.epsilon.v": 2.000612109549144, "position.fuzzy.h": 0.3304064678848415, "position.fuzzy.v": 0.8281352006823332, "position.k.h": 3.6887567046933394, "position.k.v": 3.2191656028626894, "position.observer.h": 0.4513137385091546, "position.observer.v": 0.41028572392321, "velocity.c.h": 0.3790763460631197, "velocity.c.v": 3.3878716824530657, "velocity.epsilon.h": 1.9413362127442697, "velocity.epsilon.v": 1.2004131121743447, "velocity.fuzzy.h": 0.49468088698079227, "velocity.fuzzy.v": 3.6395997127020805, "velocity.k.h": 3.778862905119284, "velocity.k.v": 1.0829935484212165, "velocity.observer.h": 3.910391701816928, "velocity.observer.v": 0.6811592189912299}
# base_gains: /work/wt26b/feso_smc_controller_pkg/config/gains_track6rap_feso_smc_gyro.yaml
# cost_weights: {"activity_weight": 0.05, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 65ee621-dirty
# search_space_rule: per_axis
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 800
# trials_done: 472
# converged: True: best 15.7108 after 472 trials, 15.7108 after 315 (0.000 %)
# shipped as gain set trackap6r by `scripts/tune_study.py ship-cascade` from results/tune26/gains_feso_smc_gyro_realistic_ap.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_gyro
    gain_table: trackap6r
    attitude:
      c: [31.48105, 31.48105, 31.48105]
      epsilon: [0.1423391, 0.1423391, 0.1423391]
      k: [5.027136, 5.027136, 5.027136]
      b0: [1.15, 0.32, 0.65]
      beta1: [1.580399, 1.580399, 1.580399]
      beta2: [0.05887046, 0.08325538, 0.08325538]
      beta3: [0.002748933, 0.004623136, 0.004623136]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.001278464, 0.001278464, 0.001278464]
        delta_beta2_scale: [4.762326e-05, 6.734947e-05, 6.734947e-05]
        delta_beta3_scale: [2.223748e-06, 3.739886e-06, 3.739886e-06]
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
    controller_type: feso_smc_gyro
    gain_table: trackap6r
    position:
      c: [9.129249, 9.129249, 0.4300739]
      epsilon: [0.009276259, 0.009276259, 0.03513529]
      k: [0.8056521, 0.8056521, 5.995883]
      b0: [2.41, 0.79, 0.92]
      beta1: [1.18549, 1.18549, 0.1703297]
      beta2: [0.04684618, 0.04684618, 0.0009670732]
      beta3: [0.001951324, 0.001951324, 5.787715e-06]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.01423475, 0.01423475, 0.000925875]
        delta_beta2_scale: [0.0005625048, 0.0005625048, 5.256798e-06]
        delta_beta3_scale: [2.343049e-05, 2.343049e-05, 3.146075e-08]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [0.9353606, 0.9353606, 13.51681]
      epsilon: [0.3164172, 0.3164172, 0.03762666]
      k: [40.07046, 40.07046, 12.35543]
      b0: [7.21, 9.35, 1.27]
      beta1: [59.08258, 59.08258, 40.00176]
      beta2: [116.3583, 116.3583, 53.33802]
      beta3: [241.5541, 241.5541, 74.9676]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.6459944, 0.6459944, 2.065308]
        delta_beta2_scale: [1.272234, 1.272234, 2.753865]
        delta_beta3_scale: [2.641093, 2.641093, 3.870609]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.09645602475988953, output_to_blade_pitch: 0.009236861382093987}
