# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc_gyro-realistic_ap-track_realistic_ap-s0
# storage: sqlite:///results/tune26e/gains_feso_smc_gyro_realistic_ap.optuna.db
# trial: 360
# cost: 13.773459670320472
# cost_terms: {"activity": 0.09422616603260289, "att_max": 8.043826277807348, "att_rms": 3.147917708762023, "divergence": 0.0, "limit": 0.0, "pos_max": 2.170407404549313, "pos_rms": 0.3170821131691844}
# raw_terms: {"activity": 1.8845233206520577, "activity_available": true, "att_max": 16.087652555614696, "att_rms": 3.147917708762023, "diverged_runs": 0, "limit": 0.0007140307033202428, "pos_max": 0.10852037022746568, "pos_rms": 0.031708211316918436}
# controller: feso_smc_gyro
# profile: realistic_ap
# training_set: heli_sim_pkg/campaigns/train/track_realistic_ap.yaml (sha1 3956e950555f)
# training_runs: ["train_helix_climb_ramp_ap/s0", "train_helix_descend_gust_ap/s0", "train_hover_payload_gust_ap/s0"]
# trials: 800
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 1.4216493466497877, "attitude.epsilon": 1.9384554097886846, "attitude.fuzzy": 0.26223557847070184, "attitude.k": 0.9792200247474521, "attitude.observer": 0.3012083581054785, "position.c.h": 1.8275731721989656, "position.c.v": 3.7645309754450684, "position.epsilon.h": 1.7417262192227416, "position.epsilon.v": 0.9640766485464078, "position.fuzzy.h": 0.3173416096903934, "position.fuzzy.v": 0.8410361608939727, "position.k.h": 1.5987021008477431, "position.k.v": 2.6507644884076385, "position.observer.h": 0.5238189643454448, "position.observer.v": 0.6141883489889778, "velocity.c.h": 0.30736059077580274, "velocity.c.v": 2.4992012369658547, "velocity.epsilon.h": 1.4004343330511004, "velocity.epsilon.v": 0.739859369904944, "velocity.fuzzy.h": 0.3860148721953524, "velocity.fuzzy.v": 3.699907184024783, "velocity.k.h": 3.9735454120114584, "velocity.k.v": 0.5697859343921818, "velocity.observer.h": 3.8745690863339606, "velocity.observer.v": 0.9952662829758998}
# base_gains: /work/main/feso_smc_controller_pkg/config/gains_track6rap_feso_smc_gyro.yaml
# cost_weights: {"activity_weight": 0.05, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: f7c4307-dirty
# search_space_rule: per_axis
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 800
# trials_done: 544
# converged: True: best 13.7735 after 544 trials, 13.7735 after 363 (0.000 %)
# picked by `scripts/tune_study.py pick` (the lowest training cost on heli_sim_pkg/campaigns/train/track_realistic_ap.yaml, profile realistic_ap, of: results/tune26e/gains_feso_smc_gyro_realistic_ap.yaml: 13.7735; feso_smc_controller_pkg/config/gains_trackap6r_feso_smc_gyro.yaml: 15.9659): results/tune26e/gains_feso_smc_gyro_realistic_ap.yaml
# shipped as gain set trackap7r by `scripts/tune_study.py ship-cascade` from results/tune26e/pick/gains_feso_smc_gyro.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_gyro
    gain_table: trackap7r
    attitude:
      c: [34.02894, 34.02894, 34.02894]
      epsilon: [0.09681092, 0.09681092, 0.09681092]
      k: [4.034372, 4.034372, 4.034372]
      b0: [1.15, 0.32, 0.65]
      beta1: [1.262389, 1.262389, 1.262389]
      beta2: [0.03756213, 0.05312086, 0.05312086]
      beta3: [0.001401017, 0.00235622, 0.00235622]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.00085812, 0.00085812, 0.00085812]
        delta_beta2_scale: [2.553319e-05, 3.610939e-05, 3.610939e-05]
        delta_beta3_scale: [9.523531e-07, 1.601662e-06, 1.601662e-06]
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
    gain_table: trackap7r
    position:
      c: [4.43883, 4.43883, 1.974415]
      epsilon: [0.005505116, 0.005505116, 0.01693137]
      k: [0.3491685, 0.3491685, 4.937203]
      b0: [2.41, 0.79, 0.92]
      beta1: [1.375943, 1.375943, 0.2549797]
      beta2: [0.06310729, 0.06310729, 0.002167154]
      beta3: [0.003050966, 0.003050966, 1.941568e-05]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.01586832, 0.01586832, 0.001407605]
        delta_beta2_scale: [0.0007277966, 0.0007277966, 1.196369e-05]
        delta_beta3_scale: [3.518582e-05, 3.518582e-05, 1.071835e-07]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [0.758404, 0.758404, 9.971221]
      epsilon: [0.228256, 0.228256, 0.02319071]
      k: [42.13484, 42.13484, 6.500454]
      b0: [7.21, 9.35, 1.27]
      beta1: [58.54133, 58.54133, 58.44802]
      beta2: [114.2362, 114.2362, 113.8723]
      beta3: [234.9762, 234.9762, 233.8544]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.4994716, 0.4994716, 3.067698]
        delta_beta2_scale: [0.9746574, 0.9746574, 5.976693]
        delta_beta3_scale: [2.004805, 2.004805, 12.27406]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.09645602475988953, output_to_blade_pitch: 0.009236861382093987}
