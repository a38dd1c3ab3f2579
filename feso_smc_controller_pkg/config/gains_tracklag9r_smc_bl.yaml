# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: smc_bl-realistic-track_lag_judged_active_realistic-s0
# storage: sqlite:///results/tune22g/gains_smc_bl_realistic.optuna.db
# trial: 0
# cost: 2.33757698369642
# cost_terms: {"activity": 0.5978792224485309, "att_max": 0.7083888299683845, "att_rms": 0.3347532178385638, "divergence": 0.0, "limit": 0.0, "pos_max": 0.5972372865904418, "pos_rms": 0.0993184268504994}
# raw_terms: {"activity": 2.989396112242654, "activity_available": true, "att_max": 4.175812437393208, "att_rms": 0.9683433308240771, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.029861864329522092, "pos_rms": 0.00993184268504994}
# controller: smc_bl
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_realistic.yaml (sha1 ad348f6d4f0a)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 800
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.bound": [0.25, 4.0], "attitude.boundary_layer": [0.25, 4.0], "attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0], "position.bound.h": [0.25, 4.0], "position.bound.v": [0.25, 4.0], "position.boundary_layer.h": [0.25, 4.0], "position.boundary_layer.v": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "velocity.bound.h": [0.25, 4.0], "velocity.bound.v": [0.25, 4.0], "velocity.boundary_layer.h": [0.25, 4.0], "velocity.boundary_layer.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0]}
# multipliers: {"attitude.bound": 1.0, "attitude.boundary_layer": 1.0, "attitude.c": 1.0, "attitude.epsilon": 1.0, "attitude.k": 1.0, "position.bound.h": 1.0, "position.bound.v": 1.0, "position.boundary_layer.h": 1.0, "position.boundary_layer.v": 1.0, "position.c.h": 1.0, "position.c.v": 1.0, "position.epsilon.h": 1.0, "position.epsilon.v": 1.0, "position.k.h": 1.0, "position.k.v": 1.0, "velocity.bound.h": 1.0, "velocity.bound.v": 1.0, "velocity.boundary_layer.h": 1.0, "velocity.boundary_layer.v": 1.0, "velocity.c.h": 1.0, "velocity.c.v": 1.0, "velocity.epsilon.h": 1.0, "velocity.epsilon.v": 1.0, "velocity.k.h": 1.0, "velocity.k.v": 1.0}
# base_gains: /work/wt22g/feso_smc_controller_pkg/config/gains_tracklag6r_smc_bl.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: bd1ba64-dirty
# search_space_rule: per_axis_filter
# exported: best of the 24 finished trials, written at 2026-12-25 01:23 UTC by --export-best without running a trial (1 asked but unfinished then: ignored)
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 800
# trials_done: 24
# converged: False: best 2.33758 after 24 trials, 2.33758 after 16 (0.000 %; fewer than the rule's 400 trials)
# cut: started 2026-12-25 00:55-00:57 UTC (nice 5, --workers 2, beside the smc and feso_smc_ro studies) and stopped by hand at 01:20 UTC, before the session's deadline for studies (01:30), as no trial had beaten trial 0 (its base) and the CPU was wanted for the eso_smc and feso_smc studies and the verdict's campaigns; far below the 400-trial minimum of the stop rule above (load average 30-53 on this 2-core machine from three sessions' studies, campaigns and builds: 15-60 s a trial); its converged line judges the trials done; exported with --export-best (docs/results.md, issue 22 G)
# shipped as gain set tracklag9r by `scripts/tune_study.py ship-cascade` from results/tune22g/gains_smc_bl_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: smc_bl
    gain_table: tracklag9r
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
    gain_table: tracklag9r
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
