# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: smc_bl-realistic-track_lag_judged_active_realistic-s0
# storage: sqlite:///results/tune22g9/gains_smc_bl_realistic.optuna.db
# trial: 297
# cost: 1.9106206706203297
# cost_terms: {"activity": 0.5453665316782657, "att_max": 0.45551859370640074, "att_rms": 0.27767141625520947, "divergence": 0.0, "limit": 0.0, "pos_max": 0.5396325489030801, "pos_rms": 0.09243158007737381}
# raw_terms: {"activity": 2.726832658391328, "activity_available": true, "att_max": 3.9099252894066003, "att_rms": 1.072825319615797, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.026981627445154005, "pos_rms": 0.009243158007737381}
# controller: smc_bl
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_realistic.yaml (sha1 ad348f6d4f0a)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 2000
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.bound": [0.25, 4.0], "attitude.boundary_layer": [0.25, 4.0], "attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0], "position.bound.h": [0.25, 4.0], "position.bound.v": [0.25, 4.0], "position.boundary_layer.h": [0.25, 4.0], "position.boundary_layer.v": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "velocity.bound.h": [0.25, 4.0], "velocity.bound.v": [0.25, 4.0], "velocity.boundary_layer.h": [0.25, 4.0], "velocity.boundary_layer.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0]}
# multipliers: {"attitude.bound": 1.051271546529695, "attitude.boundary_layer": 1.941383420539542, "attitude.c": 1.4795076721557885, "attitude.epsilon": 0.7842355589089925, "attitude.k": 2.1605996340990656, "position.bound.h": 3.349479488123948, "position.bound.v": 0.3556956414511601, "position.boundary_layer.h": 0.5477931229259273, "position.boundary_layer.v": 0.5169441461440305, "position.c.h": 1.216716505651456, "position.c.v": 0.9251021479085756, "position.epsilon.h": 0.5045940845138055, "position.epsilon.v": 0.8669685421767831, "position.k.h": 1.7780048036834746, "position.k.v": 0.6123122044515066, "velocity.bound.h": 0.4732426069487838, "velocity.bound.v": 2.0425750874989292, "velocity.boundary_layer.h": 0.26682242244607457, "velocity.boundary_layer.v": 0.8538513884899556, "velocity.c.h": 1.3763065776488324, "velocity.c.v": 3.259831416159803, "velocity.epsilon.h": 0.7431111193879467, "velocity.epsilon.v": 1.9755371882795487, "velocity.k.h": 0.6544833133730179, "velocity.k.v": 0.5410569200733876}
# base_gains: /work/main/feso_smc_controller_pkg/config/gains_tracklag6r_smc_bl.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 2c0019b
# search_space_rule: per_axis_filter
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 2000
# trials_done: 413
# converged: True: best 1.91062 after 413 trials, 1.92885 after 276 (0.945 %)
# resumed: the 22 G study of tracklag9r (exported there at 101 trials) resumed 2026-12-25 from 06:24 UTC from a copy of its storage with the same definition (--trials 2000 --until-converged 0.01 --min-trials 400 --seed 0 --batch 4, --workers 1, nice 5-12; beside the stage-2 studies, load 2-5) to the stop rule
# shipped as gain set tracklag12r by `scripts/tune_study.py ship-cascade` from results/tune22g9/gains_smc_bl_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: smc_bl
    gain_table: tracklag12r
    attitude:
      c: [12.67404, 12.67404, 12.67404]
      epsilon: [0.06966729, 0.06966729, 0.06966729]
      k: [3.217658, 3.217658, 3.217658]
      b0: [1.15, 0.32, 0.65]
      d_lower: [-16.76926, -12.45717, -14.37366]
      d_upper: [16.76926, 12.45717, 14.37366]
      u_min: [-58.477, -144.58, -138.94]
      u_max: [50.382, 144.58, 50.005]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [1.127006, 0.838851, 0.96692]
      output_to_blade_pitch: [0.002755872, 0.001037505, 0.003704741]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: smc_bl
    gain_table: tracklag12r
    position:
      c: [2.58825, 2.58825, 0.2985844]
      epsilon: [0.006376187, 0.006376187, 0.008134337]
      k: [2.0613, 2.0613, 6.673058]
      b0: [2.41, 0.79, 0.92]
      d_lower: [-0.02221995, -0.05266949, -0.03438105]
      d_upper: [0.02221995, 0.05266949, 0.03438105]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.001129027, 0.002322572, 0.01096943]
    velocity:
      c: [1.385642, 1.385642, 6.626263]
      epsilon: [0.003357476, 0.003357476, 0.3646861]
      k: [5.181284, 5.181284, 6.285242]
      b0: [7.21, 9.35, 1.27]
      d_lower: [-0.3125448, -0.7408466, -36.73445]
      d_upper: [0.3125448, 0.7408466, 36.73445]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.1085005, 0.2550157, 0.6525027]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
