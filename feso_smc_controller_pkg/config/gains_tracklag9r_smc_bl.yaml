# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: smc_bl-realistic-track_lag_judged_active_realistic-s0
# storage: sqlite:///results/tune22g/gains_smc_bl_realistic.optuna.db
# trial: 96
# cost: 2.0959844509409953
# cost_terms: {"activity": 0.6153720339384632, "att_max": 0.540257281134742, "att_rms": 0.33545833258694685, "divergence": 0.0, "limit": 0.0, "pos_max": 0.5169567249708327, "pos_rms": 0.08794007831001086}
# raw_terms: {"activity": 3.0768601696923152, "activity_available": true, "att_max": 4.046012575795642, "att_rms": 1.1561701239055877, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.02584783624854163, "pos_rms": 0.008794007831001085}
# controller: smc_bl
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_realistic.yaml (sha1 ad348f6d4f0a)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 800
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.bound": [0.25, 4.0], "attitude.boundary_layer": [0.25, 4.0], "attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0], "position.bound.h": [0.25, 4.0], "position.bound.v": [0.25, 4.0], "position.boundary_layer.h": [0.25, 4.0], "position.boundary_layer.v": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "velocity.bound.h": [0.25, 4.0], "velocity.bound.v": [0.25, 4.0], "velocity.boundary_layer.h": [0.25, 4.0], "velocity.boundary_layer.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0]}
# multipliers: {"attitude.bound": 1.2058258761295229, "attitude.boundary_layer": 1.8365113827528003, "attitude.c": 0.9036532349831093, "attitude.epsilon": 0.5464070348258133, "attitude.k": 2.546119545387418, "position.bound.h": 3.3879502629652394, "position.bound.v": 0.3356120936632054, "position.boundary_layer.h": 0.3419944369890185, "position.boundary_layer.v": 0.5130595119630499, "position.c.h": 1.222304410365886, "position.c.v": 1.4326591660035823, "position.epsilon.h": 0.5166323363715404, "position.epsilon.v": 1.1414076225520877, "position.k.h": 1.183258021972794, "position.k.v": 0.4219001074631747, "velocity.bound.h": 0.4212888108906374, "velocity.bound.v": 2.054640964099897, "velocity.boundary_layer.h": 0.33875632969672287, "velocity.boundary_layer.v": 0.5173307403183303, "velocity.c.h": 0.9133270340809424, "velocity.c.v": 2.4961572116048556, "velocity.epsilon.h": 1.538758512920025, "velocity.epsilon.v": 1.8949320506642038, "velocity.k.h": 1.1286186980714392, "velocity.k.v": 0.7536243702171547}
# base_gains: /work/wt22g/feso_smc_controller_pkg/config/gains_tracklag6r_smc_bl.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 61868b4
# search_space_rule: per_axis_filter
# exported: best of the 101 finished trials, written at 2026-12-25 01:49 UTC by --export-best without running a trial (4 asked but unfinished then: ignored)
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 800
# trials_done: 101
# converged: False: best 2.09598 after 101 trials, 2.21854 after 68 (5.524 %; fewer than the rule's 400 trials)
# cut: started 2026-12-25 00:55-00:57 UTC (nice 5, --workers 2, beside the smc and feso_smc_ro studies), stopped by hand at 01:20-01:29, resumed at 01:34 (the same command: its trials are the uninterrupted study's) and stopped by hand at 01:49 UTC, the session's deadline for studies (the verdict's campaigns had to run), far below the 400-trial minimum of the stop rule above (load average 30-55 on this 2-core machine from three sessions' studies, campaigns and builds: 15-60 s a trial); its converged line judges the trials done; exported with --export-best (docs/results.md, issue 22 G)
# shipped as gain set tracklag9r by `scripts/tune_study.py ship-cascade` from results/tune22g/gains_smc_bl_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: smc_bl
    gain_table: tracklag9r
    attitude:
      c: [7.741046, 7.741046, 7.741046]
      epsilon: [0.04853988, 0.04853988, 0.04853988]
      k: [3.791791, 3.791791, 3.791791]
      b0: [1.15, 0.32, 0.65]
      d_lower: [-19.23462, -14.28858, -16.48682]
      d_upper: [19.23462, 14.28858, 16.48682]
      u_min: [-58.477, -144.58, -138.94]
      u_max: [50.382, 144.58, 50.005]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [1.066126, 0.7935369, 0.9146877]
      output_to_blade_pitch: [0.002755872, 0.001037505, 0.003704741]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: smc_bl
    gain_table: tracklag9r
    position:
      c: [2.600137, 2.600137, 0.4624026]
      epsilon: [0.006528306, 0.006528306, 0.01070926]
      k: [1.37179, 1.37179, 4.597922]
      b0: [2.41, 0.79, 0.92]
      d_lower: [-0.02247516, -0.05327443, -0.03243981]
      d_upper: [0.02247516, 0.05327443, 0.03243981]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0007048666, 0.001450012, 0.010887]
    velocity:
      c: [0.9195221, 0.9195221, 5.073941]
      epsilon: [0.006952319, 0.006952319, 0.3498064]
      k: [8.934825, 8.934825, 8.754553]
      b0: [7.21, 9.35, 1.27]
      d_lower: [-0.2782328, -0.6595146, -36.95144]
      d_upper: [0.2782328, 0.6595146, 36.95144]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.1377516, 0.3237666, 0.3953378]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
