# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: smc-realistic-track_lag_judged_active_realistic-s0
# storage: sqlite:///results/tune22g/gains_smc_realistic.optuna.db
# trial: 477
# cost: 1.9950850745874793
# cost_terms: {"activity": 0.43888527373596203, "att_max": 0.47888132648316994, "att_rms": 0.2740661087179584, "divergence": 0.0, "limit": 0.0, "pos_max": 0.6782056726230465, "pos_rms": 0.12504669302734242}
# raw_terms: {"activity": 2.1944263686798102, "activity_available": true, "att_max": 3.690564875976604, "att_rms": 0.939597228423245, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.033910283631152324, "pos_rms": 0.012504669302734242}
# controller: smc
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_realistic.yaml (sha1 df23b5f84405)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 800
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.bound": [0.25, 4.0], "attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0], "position.bound.h": [0.25, 4.0], "position.bound.v": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "velocity.bound.h": [0.25, 4.0], "velocity.bound.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0]}
# multipliers: {"attitude.bound": 0.32473775129592525, "attitude.c": 1.132676782869283, "attitude.epsilon": 0.2951684296497409, "attitude.k": 0.8995060880430388, "position.bound.h": 0.48603925468485487, "position.bound.v": 1.43347098684503, "position.c.h": 1.906560098415964, "position.c.v": 2.4992696876948948, "position.epsilon.h": 2.756275650781429, "position.epsilon.v": 0.26933061127171093, "position.k.h": 0.2594769112267294, "position.k.v": 0.8590764006773635, "velocity.bound.h": 0.4320364107250758, "velocity.bound.v": 1.0880296920201313, "velocity.c.h": 0.39322171208711615, "velocity.c.v": 0.3505638844103714, "velocity.epsilon.h": 1.2083193159175518, "velocity.epsilon.v": 2.7421772670611246, "velocity.k.h": 1.776954127932171, "velocity.k.v": 0.34760019092484024}
# base_gains: /work/wt22g/feso_smc_controller_pkg/config/gains_tracklag8r_smc.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 90683a7-dirty
# search_space_rule: per_axis_filter
# exported: best of the 484 finished trials, written at 2026-12-25 01:30 UTC by --export-best without running a trial (4 asked but unfinished then: ignored)
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 800
# trials_done: 484
# converged: False: best 1.99509 after 484 trials, 2.04829 after 323 (2.598 %)
# cut: the study (started 00:37 UTC by the session's lead, nice 0) was still running at the session's deadline for studies; its best finished trial exported at 01:30 UTC with --export-best without stopping it (load average 30-53 on this 2-core machine from three sessions' studies, campaigns and builds); not converged (still improving, above); the training set's file then was commit 4435e36's (its sha1 above: base_gains tracklag8r, the same base, runs and cost as the per-type mapping gives this type since)
# shipped as gain set tracklag9r by `scripts/tune_study.py ship-cascade` from results/tune22g/gains_smc_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: smc
    gain_table: tracklag9r
    attitude:
      c: [14.93544, 14.93544, 14.93544]
      epsilon: [0.03042127, 0.03042127, 0.03042127]
      k: [14.16043, 14.16043, 14.16043]
      b0: [1.15, 0.32, 0.65]
      d_lower: [-0.4782108, -0.355242, -0.4098954]
      d_upper: [0.4782108, 0.355242, 0.4098954]
      u_min: [-58.477, -144.58, -138.94]
      u_max: [50.382, 144.58, 50.005]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
      output_to_blade_pitch: [0.002755872, 0.001037505, 0.003704741]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: smc
    gain_table: tracklag9r
    position:
      c: [5.323531, 5.323531, 9.075101]
      epsilon: [0.003967562, 0.003967562, 0.002211101]
      k: [0.07191333, 0.07191333, 0.679639]
      b0: [2.41, 0.79, 0.92]
      d_lower: [-0.0006219256, -0.001474195, -0.03467495]
      d_upper: [0.0006219256, 0.001474195, 0.03467495]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [2.282794, 2.282794, 11.71685]
      epsilon: [0.07546984, 0.07546984, 1.412832]
      k: [3.026944, 3.026944, 3.176645]
      b0: [7.21, 9.35, 1.27]
      d_lower: [-0.1713596, -0.4061858, -5.804653]
      d_upper: [0.1713596, 0.4061858, 5.804653]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
