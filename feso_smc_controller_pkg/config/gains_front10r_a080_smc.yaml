# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: smc-realistic-track_lag_judged_active_measured_realistic-s0
# storage: sqlite:///results/front22h/f_gains_smc_realistic.optuna.db
# trial: 232
# cost: 1.915429506707072
# cost_terms: {"activity": 0.23564161190886612, "att_max": 0.5582561668702556, "att_rms": 0.34298792867512523, "divergence": 0.0, "limit": 0.0, "pos_max": 0.6763519593355276, "pos_rms": 0.10219183991729738}
# raw_terms: {"activity": 1.1782080595443305, "activity_available": true, "att_max": 3.8895764940542747, "att_rms": 1.09495975359774, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.033817597966776386, "pos_rms": 0.01021918399172974}
# controller: smc
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_measured_realistic.yaml (sha1 2b8b3c63aa10)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 276
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.bound": [0.25, 4.0], "attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0], "position.bound.h": [0.25, 4.0], "position.bound.v": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "velocity.bound.h": [0.25, 4.0], "velocity.bound.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0]}
# multipliers: {"attitude.bound": 0.37965503030540293, "attitude.c": 1.1548372483458313, "attitude.epsilon": 1.1602864225231075, "attitude.k": 0.6421637320442769, "position.bound.h": 1.4127271977327909, "position.bound.v": 3.564900793833106, "position.c.h": 1.0449317718280793, "position.c.v": 3.6755026084850613, "position.epsilon.h": 1.7822416400188048, "position.epsilon.v": 0.3017744024502579, "position.k.h": 3.6860259417926104, "position.k.v": 1.2356614557335368, "velocity.bound.h": 0.590924272064398, "velocity.bound.v": 0.7412247904207432, "velocity.c.h": 0.7882629273905041, "velocity.c.v": 0.46484005310001636, "velocity.epsilon.h": 1.813212384668878, "velocity.epsilon.v": 0.9045271283056165, "velocity.k.h": 0.9812499178306269, "velocity.k.v": 0.8236343646982907}
# base_gains: /work/wt22h/feso_smc_controller_pkg/config/gains_tracklag8rm_smc.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 41b4792-dirty
# search_space_rule: per_axis_filter
# exported: trial 232 (not the study's best: trial 241, cost 1.81715) of the 276 finished trials, written at 2026-12-25 03:45 UTC by --export-best without running a trial (0 asked but unfinished then: ignored)
# front_point: a front point, not the study's best (issue 22 H): trial 232, position cost 0.778544 (terms pos_rms + pos_max), activity 1.17821 rad/s, training cost 1.91543
# front_level: activity <= 0.8 x the training activity of smc's trial 241 (1.601 rad/s, study 'smc-realistic-track_lag_judged_active_measured_realistic-s0' in results/front22h/f_gains_smc_realistic.optuna.db) = 1.28102 rad/s; the least position cost of the 276 finished, non-diverged trials of the 276 there
# shipped as gain set front10r_a080 by `scripts/tune_study.py ship-cascade` from results/front22h/exp10/gains_front10r_a080_smc.yaml
attitude_controller:
  ros__parameters:
    controller_type: smc
    gain_table: front10r_a080
    attitude:
      c: [15.22765, 15.22765, 15.22765]
      epsilon: [0.1195839, 0.1195839, 0.1195839]
      k: [10.10923, 10.10923, 10.10923]
      b0: [1.15, 0.32, 0.65]
      d_lower: [-0.5590823, -0.4153179, -0.4792139]
      d_upper: [0.5590823, 0.4153179, 0.4792139]
      u_min: [-58.477, -144.58, -138.94]
      u_max: [50.382, 144.58, 50.005]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
      output_to_blade_pitch: [0.002755872, 0.001037505, 0.003704741]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: smc
    gain_table: front10r_a080
    position:
      c: [2.917677, 2.917677, 13.34612]
      epsilon: [0.002565474, 0.002565474, 0.002477452]
      k: [1.021572, 1.021572, 0.9775658]
      b0: [2.41, 0.79, 0.92]
      d_lower: [-0.001807696, -0.004284912, -0.08623317]
      d_upper: [0.001807696, 0.004284912, 0.08623317]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      acceleration_source: measured
      c: [4.576151, 4.576151, 15.53628]
      epsilon: [0.1132506, 0.1132506, 0.4660329]
      k: [1.671505, 1.671505, 7.527021]
      b0: [7.21, 9.35, 1.27]
      d_lower: [-0.2343797, -0.5555667, -3.954444]
      d_upper: [0.2343797, 0.5555667, 3.954444]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
