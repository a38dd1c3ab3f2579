# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: smc-realistic_ap-track_realistic_ap-s0
# storage: sqlite:///results/tune26/gains_smc_realistic_ap.optuna.db
# trial: 393
# cost: 6.769278038082634
# cost_terms: {"activity": 0.17851597665488167, "att_max": 3.7882975801027072, "att_rms": 1.3622775426463811, "divergence": 0.0, "limit": 0.0, "pos_max": 1.2298791850865491, "pos_rms": 0.21030775359211484}
# raw_terms: {"activity": 3.570319533097633, "activity_available": true, "att_max": 7.5765951602054145, "att_rms": 1.3622775426463811, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.06149395925432746, "pos_rms": 0.02103077535921148}
# controller: smc
# profile: realistic_ap
# training_set: heli_sim_pkg/campaigns/train/track_realistic_ap.yaml (sha1 3956e950555f)
# training_runs: ["train_helix_climb_ramp_ap/s0", "train_helix_descend_gust_ap/s0", "train_hover_payload_gust_ap/s0"]
# trials: 800
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.bound": [0.25, 4.0], "attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0], "position.bound.h": [0.25, 4.0], "position.bound.v": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "velocity.bound.h": [0.25, 4.0], "velocity.bound.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0]}
# multipliers: {"attitude.bound": 0.6464135958720716, "attitude.c": 0.8277001498151086, "attitude.epsilon": 0.29113282913747246, "attitude.k": 2.1000329088721483, "position.bound.h": 0.2892342601377542, "position.bound.v": 0.44981952512182505, "position.c.h": 0.6250849334514033, "position.c.v": 0.6569776795545881, "position.epsilon.h": 1.6165274605099094, "position.epsilon.v": 0.3509550425714577, "position.k.h": 0.31308109821517743, "position.k.v": 1.6504972958206119, "velocity.bound.h": 2.4068722776939317, "velocity.bound.v": 2.0448456914532227, "velocity.c.h": 0.32911841443515916, "velocity.c.v": 0.5149594961395644, "velocity.epsilon.h": 2.0541262099030235, "velocity.epsilon.v": 2.3403902323161834, "velocity.k.h": 1.1020083275618788, "velocity.k.v": 0.38552890045835664}
# base_gains: /work/wt26b/feso_smc_controller_pkg/config/gains_track6rap_smc.yaml
# cost_weights: {"activity_weight": 0.05, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 65ee621-dirty
# search_space_rule: per_axis
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 800
# trials_done: 592
# converged: True: best 6.76928 after 592 trials, 6.76928 after 395 (0.000 %)
# shipped as gain set trackap6r by `scripts/tune_study.py ship-cascade` from results/tune26/gains_smc_realistic_ap.yaml
# picked by `scripts/tune_study.py pick` (the lowest training cost on heli_sim_pkg/campaigns/train/track_realistic_ap.yaml, profile realistic_ap, of: results/tune26e/gains_smc_realistic_ap.yaml: 7.70229; feso_smc_controller_pkg/config/gains_trackap6r_smc.yaml: 7.62324): feso_smc_controller_pkg/config/gains_trackap6r_smc.yaml
# shipped as gain set trackap7r by `scripts/tune_study.py ship-cascade` from results/tune26e/pick/gains_smc.yaml
attitude_controller:
  ros__parameters:
    controller_type: smc
    gain_table: trackap7r
    attitude:
      c: [10.09483, 10.09483, 10.09483]
      epsilon: [0.008364322, 0.008364322, 0.008364322]
      k: [30.92939, 30.92939, 30.92939]
      b0: [1.15, 0.32, 0.65]
      d_lower: [-1.730178, -1.285274, -1.48301]
      d_upper: [1.730178, 1.285274, 1.48301]
      u_min: [-470.9343560998579, -289.6666983268665, -125.04862818607972]
      u_max: [465.6714274293779, 289.6666983268665, 53.856949640448036]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
      output_to_blade_pitch: [0.0003203055173005299, 0.0005178365371870832, 0.003912678455887725]
      trim_rad: [0.0008428725451569419, 0.0, 0.13927507344198878]
position_controller:
  ros__parameters:
    controller_type: smc
    gain_table: trackap7r
    position:
      c: [0.09483776, 0.09483776, 1.172047]
      epsilon: [0.003186625, 0.003186625, 0.001374646]
      k: [0.06495359, 0.06495359, 2.630391]
      b0: [2.41, 0.79, 0.92]
      d_lower: [-0.009159338, -0.02171103, -0.08429577]
      d_upper: [0.009159338, 0.02171103, 0.08429577]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [1.526386, 1.526386, 1.750947]
      epsilon: [0.0955546, 0.0955546, 0.1636326]
      k: [2.089504, 2.089504, 1.511951]
      b0: [7.21, 9.35, 1.27]
      d_lower: [-2.457477, -5.825129, -63.8529]
      d_upper: [2.457477, 5.825129, 63.8529]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.09645602475988953, output_to_blade_pitch: 0.009236861382093987}
