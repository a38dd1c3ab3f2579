# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc_gyro-realistic-track_realistic-s0
# storage: sqlite:////work/wt22b/results/tune22/gains_feso_smc_gyro_realistic.optuna.db
# trial: 786
# cost: 4.293869129656499
# cost_terms: {"activity": 0.028094421129923792, "att_max": 1.521768018671742, "att_rms": 0.5931646031310406, "divergence": 0.0, "limit": 0.0, "pos_max": 1.8499736267138887, "pos_rms": 0.3008684600099042}
# raw_terms: {"activity": 0.5618884225984758, "activity_available": true, "att_max": 3.043536037343484, "att_rms": 0.5931646031310406, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.09249868133569443, "pos_rms": 0.030086846000990423}
# controller: feso_smc_gyro
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_realistic.yaml (sha1 e96730da277d)
# training_runs: ["train_helix_climb_ramp/s0", "train_helix_descend_gust/s0", "train_hover_payload_gust/s0"]
# trials: 800
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 1.4522555755644047, "attitude.epsilon": 3.2711509563374834, "attitude.fuzzy": 0.28506999192114135, "attitude.k": 0.49942175707944353, "attitude.observer": 0.47771087308073235, "position.c.h": 3.7964286546216752, "position.c.v": 0.8198022471218688, "position.epsilon.h": 0.2677009636190105, "position.epsilon.v": 1.4874558838868015, "position.fuzzy.h": 3.1533536653472938, "position.fuzzy.v": 0.5695474089258126, "position.k.h": 0.37417001313984916, "position.k.v": 3.1908850341467505, "position.observer.h": 1.673898207556338, "position.observer.v": 0.2645536626175518, "velocity.c.h": 2.3346324821706386, "velocity.c.v": 3.7749671991102027, "velocity.epsilon.h": 3.514166572308914, "velocity.epsilon.v": 0.6758152397207488, "velocity.fuzzy.h": 3.5771939255133787, "velocity.fuzzy.v": 2.2958860028215833, "velocity.k.h": 3.7118473177135036, "velocity.k.v": 3.9935485605903422, "velocity.observer.h": 0.9912481804179297, "velocity.observer.v": 3.8527758089435977}
# base_gains: /work/wt22b/feso_smc_controller_pkg/config/gains_optuna6r_feso_smc_gyro.yaml
# cost_weights: {"activity_weight": 0.05, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 32507da-dirty
# search_space_rule: per_axis
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 120, at most 800
# trials_done: 800
# converged: False: best 4.29387 after 800 trials, 4.48482 after 534 (4.258 %)
# shipped as gain set track6r by `scripts/tune_study.py ship-cascade` from results/tune22/gains_feso_smc_gyro_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_gyro
    gain_table: track6r
    attitude:
      c: [23.93624, 23.93624, 23.93624]
      epsilon: [0.0499423, 0.0499423, 0.0499423]
      k: [4.119985, 4.119985, 4.119985]
      b0: [1.15, 0.32, 0.65]
      beta1: [4.191082, 4.191082, 4.191082]
      beta2: [0.4140151, 0.5855056, 0.5855056]
      beta3: [0.05126752, 0.08622134, 0.08622134]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.01086399, 0.01086399, 0.01086399]
        delta_beta2_scale: [0.001073197, 0.00151773, 0.00151773]
        delta_beta3_scale: [0.000132894, 0.0002235003, 0.0002235003]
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
    controller_type: feso_smc_gyro
    gain_table: track6r
    position:
      c: [2.428811, 2.428811, 0.5244783]
      epsilon: [0.003160724, 0.003160724, 0.01756227]
      k: [0.2184075, 0.2184075, 1.862558]
      b0: [2.41, 0.79, 0.92]
      beta1: [2.626753, 2.626753, 0.415149]
      beta2: [0.2299943, 0.2299943, 0.005744954]
      beta3: [0.02122725, 0.02122725, 8.380075e-05]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.09546028, 0.09546028, 0.002724988]
        delta_beta2_scale: [0.008358349, 0.008358349, 3.770919e-05]
        delta_beta3_scale: [0.0007714311, 0.0007714311, 5.500581e-07]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [2.467473, 2.467473, 3.989763]
      epsilon: [0.1629894, 0.1629894, 0.03134476]
      k: [10.60384, 10.60384, 11.40859]
      b0: [7.21, 9.35, 1.27]
      beta1: [15.10912, 15.10912, 58.72601]
      beta2: [7.609515, 7.609515, 114.9581]
      beta3: [4.039742, 4.039742, 237.2071]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.3339514, 0.3339514, 0.8330719]
        delta_beta2_scale: [0.1681904, 0.1681904, 1.630766]
        delta_beta3_scale: [0.08928898, 0.08928898, 3.364958]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
