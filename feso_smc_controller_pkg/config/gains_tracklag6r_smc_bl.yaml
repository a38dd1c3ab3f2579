# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: smc_bl-realistic-track_lag_realistic-s0
# storage: sqlite:///results/tune22c/gains_smc_bl_realistic.optuna.db
# trial: 103
# cost: 3.321497796243484
# cost_terms: {"activity": 0.16022404522969677, "att_max": 1.6094369535162563, "att_rms": 0.7391884651497654, "divergence": 0.0, "limit": 0.0, "pos_max": 0.6967768343555155, "pos_rms": 0.1158714979922493}
# raw_terms: {"activity": 3.204480904593935, "activity_available": true, "att_max": 3.2188739070325125, "att_rms": 0.7391884651497654, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.03483884171777577, "pos_rms": 0.01158714979922493}
# controller: smc_bl
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_realistic.yaml (sha1 577b00e5410a)
# training_runs: ["train_helix_climb_ramp/s0", "train_helix_descend_gust/s0", "train_hover_payload_gust/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025/s0"]
# trials: 300
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.bound": [0.25, 4.0], "attitude.boundary_layer": [0.25, 4.0], "attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0], "position.bound.h": [0.25, 4.0], "position.bound.v": [0.25, 4.0], "position.boundary_layer.h": [0.25, 4.0], "position.boundary_layer.v": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "velocity.bound.h": [0.25, 4.0], "velocity.bound.v": [0.25, 4.0], "velocity.boundary_layer.h": [0.25, 4.0], "velocity.boundary_layer.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0]}
# multipliers: {"attitude.bound": 0.8437269842884542, "attitude.boundary_layer": 1.093480825358115, "attitude.c": 1.229383772951991, "attitude.epsilon": 0.5082062178498783, "attitude.k": 0.3929936204850171, "position.bound.h": 0.4832696152645518, "position.bound.v": 0.8623267150017712, "position.boundary_layer.h": 1.5926653210192587, "position.boundary_layer.v": 1.2639315999543754, "position.c.h": 1.666141127621827, "position.c.v": 0.9841965756650178, "position.epsilon.h": 1.0922925134737689, "position.epsilon.v": 1.9297358727223557, "position.k.h": 0.9975502593149522, "position.k.v": 3.5206829361983654, "velocity.bound.h": 0.575048709806921, "velocity.bound.v": 0.5969958989451456, "velocity.boundary_layer.h": 1.23467013017459, "velocity.boundary_layer.v": 1.00776356584109, "velocity.c.h": 0.5372214325787609, "velocity.c.v": 0.7673686196840889, "velocity.epsilon.h": 0.30180594700469676, "velocity.epsilon.v": 1.563383229396317, "velocity.k.h": 1.7456613214529884, "velocity.k.v": 1.7870388260508205}
# base_gains: /work/wt22/feso_smc_controller_pkg/config/gains_track6r_smc_bl.yaml
# cost_weights: {"activity_weight": 0.05, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 47b2d9f-dirty
# search_space_rule: per_axis
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 300
# trials_done: 300
# converged: True: best 3.3215 after 300 trials, 3.3215 after 200 (0.000 %)
# cut: stopped by hand at 2026-12-24 16:13 UTC (the session's deadline for studies, load 20-26 on this 2-core machine) before the 400-trial minimum of the stop rule above; its converged line judges the trials done (docs/results.md, issue 22 C)
# shipped as gain set tracklag6r by `scripts/tune_study.py ship-cascade` from results/tune22c/gains_smc_bl_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: smc_bl
    gain_table: tracklag6r
    attitude:
      c: [8.56639, 8.56639, 8.56639]
      epsilon: [0.08883465, 0.08883465, 0.08883465]
      k: [1.489243, 1.489243, 1.489243]
      b0: [1.15, 0.32, 0.65]
      d_lower: [-15.95141, -11.84962, -13.67264]
      d_upper: [15.95141, 11.84962, 13.67264]
      u_min: [-58.477, -144.58, -138.94]
      u_max: [50.382, 144.58, 50.005]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.5805172, 0.4320893, 0.4980572]
      output_to_blade_pitch: [0.002755872, 0.001037505, 0.003704741]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: smc_bl
    gain_table: tracklag6r
    position:
      c: [2.127242, 2.127242, 0.3227583]
      epsilon: [0.01263627, 0.01263627, 0.009382505]
      k: [1.159333, 1.159333, 10.89813]
      b0: [2.41, 0.79, 0.92]
      d_lower: [-0.006633852, -0.01572468, -0.09665863]
      d_upper: [0.006633852, 0.01572468, 0.09665863]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.002061047, 0.004239871, 0.02121976]
    velocity:
      c: [1.006783, 1.006783, 2.032701]
      epsilon: [0.004518135, 0.004518135, 0.184601]
      k: [7.916602, 7.916602, 11.6166]
      b0: [7.21, 9.35, 1.27]
      d_lower: [-0.6604325, -1.565469, -17.98438]
      d_upper: [0.6604325, 1.565469, 17.98438]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.4066392, 0.9557507, 0.7641877]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
