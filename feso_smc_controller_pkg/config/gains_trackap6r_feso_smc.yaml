# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc-realistic_ap-track_realistic_ap-s0
# storage: sqlite:////work/wt26c/results/tune26c/gains_feso_smc_realistic_ap.optuna.db
# trial: 358
# cost: 40.006895592598696
# cost_terms: {"activity": 0.1836352292601067, "att_max": 2.7975842748772175, "att_rms": 1.1549345376519904, "divergence": 0.0, "limit": 0.0, "pos_max": 31.231235548814162, "pos_rms": 4.639506001995221}
# raw_terms: {"activity": 3.6727045852021334, "activity_available": true, "att_max": 5.595168549754435, "att_rms": 1.1549345376519904, "diverged_runs": 0, "limit": 0.0, "pos_max": 1.561561777440708, "pos_rms": 0.46395060019952206}
# controller: feso_smc
# profile: realistic_ap
# training_set: heli_sim_pkg/campaigns/train/track_realistic_ap.yaml (sha1 3956e950555f)
# training_runs: ["train_helix_climb_ramp_ap/s0", "train_helix_descend_gust_ap/s0", "train_hover_payload_gust_ap/s0"]
# trials: 800
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 2.752324338447365, "attitude.epsilon": 2.629534479263504, "attitude.fuzzy": 0.9390563761256376, "attitude.k": 3.9510108428248096, "attitude.observer": 0.9620938911160164, "position.c.h": 2.56561472729039, "position.c.v": 0.9356429505122786, "position.epsilon.h": 3.5543942155170067, "position.epsilon.v": 1.1738009359817327, "position.fuzzy.h": 0.3020532654998011, "position.fuzzy.v": 0.4248259281685, "position.k.h": 0.3055013527021432, "position.k.v": 3.4636853409046897, "position.observer.h": 0.2854342112882562, "position.observer.v": 0.3533860804584661, "velocity.c.h": 0.6093198685216463, "velocity.c.v": 3.756893654931286, "velocity.epsilon.h": 0.7146206205461497, "velocity.epsilon.v": 0.472195991361405, "velocity.fuzzy.h": 0.2754546544351592, "velocity.fuzzy.v": 3.8760208094248183, "velocity.k.h": 2.255883862467904, "velocity.k.v": 0.976593813984118, "velocity.observer.h": 0.6426233276322356, "velocity.observer.v": 0.9479583734190659}
# base_gains: /work/wt26c/feso_smc_controller_pkg/config/gains_track6rap_feso_smc.yaml
# cost_weights: {"activity_weight": 0.05, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: f623e65
# search_space_rule: per_axis
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 800
# trials_done: 400
# converged: True: best 40.0069 after 400 trials, 40.3075 after 267 (0.746 %)
# shipped as gain set trackap6r by `scripts/tune_study.py ship-cascade` from results/tune26c/gains_feso_smc_realistic_ap.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc
    gain_table: trackap6r
    attitude:
      c: [52.53337, 52.53337, 52.53337]
      epsilon: [1.142935, 1.142935, 1.142935]
      k: [15.11535, 15.11535, 15.11535]
      b0: [1.15, 0.32, 0.65]
      beta1: [69.63433, 69.63433, 69.63433]
      beta2: [114.2907, 161.6314, 161.6314]
      beta3: [235.1441, 395.4637, 395.4637]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [1.046314, 1.046314, 1.046314]
        delta_beta2_scale: [1.717315, 2.428651, 2.428651]
        delta_beta3_scale: [3.533242, 5.942182, 5.942182]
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
    controller_type: feso_smc
    gain_table: trackap6r
    position:
      c: [0.6942202, 0.6942202, 1.018541]
      epsilon: [0.1262999, 0.1262999, 0.03942061]
      k: [0.2552589, 0.2552589, 1.086521]
      b0: [2.41, 0.79, 0.92]
      beta1: [1.496208, 1.496208, 2.664515]
      beta2: [0.07462127, 0.07462127, 0.2366547]
      beta3: [0.003922943, 0.003922943, 0.02215598]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.003510294, 0.003510294, 0.005540546]
        delta_beta2_scale: [0.000175071, 0.000175071, 0.0004920954]
        delta_beta3_scale: [9.203726e-06, 9.203726e-06, 4.607072e-05]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [0.2921103, 0.2921103, 1.199918]
      epsilon: [0.0217858, 0.0217858, 0.009697772]
      k: [9.799774, 9.799774, 4.007488]
      b0: [7.21, 9.35, 1.27]
      beta1: [5.196435, 5.196435, 27.96176]
      beta2: [0.9000979, 0.9000979, 26.062]
      beta3: [0.1643437, 0.1643437, 25.60529]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.008595775, 0.008595775, 0.3804256]
        delta_beta2_scale: [0.001488913, 0.001488913, 0.3545788]
        delta_beta3_scale: [0.000271852, 0.000271852, 0.3483655]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.09645602475988953, output_to_blade_pitch: 0.009236861382093987}
