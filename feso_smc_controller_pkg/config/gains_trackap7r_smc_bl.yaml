# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: smc_bl-realistic_ap-track_realistic_ap-s0
# storage: sqlite:///results/tune26/gains_smc_bl_realistic_ap.optuna.db
# trial: 367
# cost: 5.678687680707764
# cost_terms: {"activity": 0.17523991894928184, "att_max": 3.0140365509878686, "att_rms": 1.3912343862450876, "divergence": 0.0, "limit": 0.0, "pos_max": 0.9372170152204543, "pos_rms": 0.16095980930507112}
# raw_terms: {"activity": 3.5047983789856363, "activity_available": true, "att_max": 6.028073101975737, "att_rms": 1.3912343862450876, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.04686085076102271, "pos_rms": 0.01609598093050711}
# controller: smc_bl
# profile: realistic_ap
# training_set: heli_sim_pkg/campaigns/train/track_realistic_ap.yaml (sha1 3956e950555f)
# training_runs: ["train_helix_climb_ramp_ap/s0", "train_helix_descend_gust_ap/s0", "train_hover_payload_gust_ap/s0"]
# trials: 800
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.bound": [0.25, 4.0], "attitude.boundary_layer": [0.25, 4.0], "attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0], "position.bound.h": [0.25, 4.0], "position.bound.v": [0.25, 4.0], "position.boundary_layer.h": [0.25, 4.0], "position.boundary_layer.v": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "velocity.bound.h": [0.25, 4.0], "velocity.bound.v": [0.25, 4.0], "velocity.boundary_layer.h": [0.25, 4.0], "velocity.boundary_layer.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0]}
# multipliers: {"attitude.bound": 2.3724151925060957, "attitude.boundary_layer": 1.4716681844488664, "attitude.c": 1.4821751776743752, "attitude.epsilon": 0.5751326498852747, "attitude.k": 0.2936609579928427, "position.bound.h": 0.6088118617201614, "position.bound.v": 0.26215688566167944, "position.boundary_layer.h": 2.2164532778382156, "position.boundary_layer.v": 3.1356929026716793, "position.c.h": 0.5116620995512626, "position.c.v": 1.7508890115062752, "position.epsilon.h": 1.604704657619518, "position.epsilon.v": 0.612374253927144, "position.k.h": 0.3863248443245601, "position.k.v": 1.4608719139479183, "velocity.bound.h": 3.6817097970239767, "velocity.bound.v": 1.1049060919231184, "velocity.boundary_layer.h": 3.051760964028357, "velocity.boundary_layer.v": 0.7684470411182655, "velocity.c.h": 0.44585737213021986, "velocity.c.v": 1.6270923250278846, "velocity.epsilon.h": 0.2538579982856505, "velocity.epsilon.v": 1.3769362123341817, "velocity.k.h": 2.0852002038302686, "velocity.k.v": 0.29597724731911856}
# base_gains: /work/wt26b/feso_smc_controller_pkg/config/gains_track6rap_smc_bl.yaml
# cost_weights: {"activity_weight": 0.05, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 65ee621-dirty
# search_space_rule: per_axis
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 800
# trials_done: 400
# converged: True: best 5.67869 after 400 trials, 5.72536 after 267 (0.815 %)
# shipped as gain set trackap6r by `scripts/tune_study.py ship-cascade` from results/tune26/gains_smc_bl_realistic_ap.yaml
# picked by `scripts/tune_study.py pick` (the lowest training cost on heli_sim_pkg/campaigns/train/track_realistic_ap.yaml, profile realistic_ap, of: results/tune26e/gains_smc_bl_realistic_ap.yaml: 5.70783; feso_smc_controller_pkg/config/gains_trackap6r_smc_bl.yaml: 5.54378): feso_smc_controller_pkg/config/gains_trackap6r_smc_bl.yaml
# shipped as gain set trackap7r by `scripts/tune_study.py ship-cascade` from results/tune26e/pick/gains_smc_bl.yaml
attitude_controller:
  ros__parameters:
    controller_type: smc_bl
    gain_table: trackap7r
    attitude:
      c: [10.32785, 10.32785, 10.32785]
      epsilon: [0.1005334, 0.1005334, 0.1005334]
      k: [1.112824, 1.112824, 1.112824]
      b0: [1.15, 0.32, 0.65]
      d_lower: [-44.85262, -33.3191, -38.44511]
      d_upper: [44.85262, 33.3191, 38.44511]
      u_min: [-470.9343560998579, -289.6666983268665, -125.04862818607972]
      u_max: [465.6714274293779, 289.6666983268665, 53.856949640448036]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.7812927, 0.5815301, 0.6703135]
      output_to_blade_pitch: [0.0003203055173005299, 0.0005178365371870832, 0.003912678455887725]
      trim_rad: [0.0008428725451569419, 0.0, 0.13927507344198878]
position_controller:
  ros__parameters:
    controller_type: smc_bl
    gain_table: trackap7r
    position:
      c: [0.6532636, 0.6532636, 0.5741881]
      epsilon: [0.01856415, 0.01856415, 0.002977405]
      k: [0.448979, 0.448979, 4.522071]
      b0: [2.41, 0.79, 0.92]
      d_lower: [-0.008357173, -0.01980959, -0.0293853]
      d_upper: [0.008357173, 0.01980959, 0.0293853]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.002868283, 0.005900471, 0.05264418]
    velocity:
      c: [0.8355617, 0.8355617, 4.310044]
      epsilon: [0.003800338, 0.003800338, 0.1625857]
      k: [9.456416, 9.456416, 1.923993]
      b0: [7.21, 9.35, 1.27]
      d_lower: [-4.228374, -10.02281, -33.28506]
      d_upper: [4.228374, 10.02281, 33.28506]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [1.005099, 2.36235, 0.5827139]
    collective: {trim_rad: 0.09645602475988953, output_to_blade_pitch: 0.009236861382093987}
