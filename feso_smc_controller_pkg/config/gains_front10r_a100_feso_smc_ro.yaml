# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc_ro-realistic-track_lag_judged_active_measured_realistic-s0
# storage: sqlite:///results/front22h/f_gains_feso_smc_ro_realistic.optuna.db
# trial: 220
# cost: 1.699930582163114
# cost_terms: {"activity": 0.30943108283190224, "att_max": 0.3970870990483078, "att_rms": 0.19927973560982093, "divergence": 0.0, "limit": 0.0, "pos_max": 0.6897985814195235, "pos_rms": 0.10433408325355968}
# raw_terms: {"activity": 1.5471554141595107, "activity_available": true, "att_max": 5.181731690099676, "att_rms": 1.382633078993862, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.03448992907097617, "pos_rms": 0.01043340832535597}
# controller: feso_smc_ro
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_measured_realistic.yaml (sha1 2b8b3c63aa10)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 256
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.acceleration_filter": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 0.7971742447049948, "attitude.epsilon": 1.2065708932885075, "attitude.fuzzy": 0.8085992705065367, "attitude.k": 0.6145965531219009, "attitude.observer": 3.9272294586312877, "position.c.h": 2.348082519934669, "position.c.v": 0.3460598876977082, "position.epsilon.h": 1.9246138819531142, "position.epsilon.v": 1.2651308954921099, "position.fuzzy.h": 1.313431591738885, "position.fuzzy.v": 1.271557253274557, "position.k.h": 0.5380012169413053, "position.k.v": 3.2072562607512656, "position.observer.h": 0.31708171953976677, "position.observer.v": 0.7015468708980183, "velocity.acceleration_filter": 1.4873025524862384, "velocity.c.h": 1.097343435218442, "velocity.c.v": 0.37655705228095687, "velocity.epsilon.h": 1.1862978099246257, "velocity.epsilon.v": 2.8189650002934012, "velocity.fuzzy.h": 2.8038651843564413, "velocity.fuzzy.v": 3.4575586268844685, "velocity.k.h": 1.9531117812757708, "velocity.k.v": 1.1925096146753011, "velocity.observer.h": 2.591241504746248, "velocity.observer.v": 1.2914153162308686}
# base_gains: /work/wt22h/feso_smc_controller_pkg/config/gains_tracklag8rm_feso_smc_ro.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 41b4792-dirty
# search_space_rule: per_axis_filter
# exported: trial 220 (not the study's best: trial 250, cost 1.69691) of the 256 finished trials, written at 2026-12-25 03:45 UTC by --export-best without running a trial (0 asked but unfinished then: ignored)
# front_point: a front point, not the study's best (issue 22 H): trial 220, position cost 0.794133 (terms pos_rms + pos_max), activity 1.54716 rad/s, training cost 1.69993
# front_level: activity <= 1 x the training activity of smc's trial 241 (1.601 rad/s, study 'smc-realistic-track_lag_judged_active_measured_realistic-s0' in results/front22h/f_gains_smc_realistic.optuna.db) = 1.60127 rad/s; the least position cost of the 256 finished, non-diverged trials of the 256 there
# shipped as gain set front10r_a100 by `scripts/tune_study.py ship-cascade` from results/front22h/exp10/gains_front10r_a100_feso_smc_ro.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_ro
    gain_table: front10r_a100
    attitude:
      observer_order: reduced
      c: [9.278, 9.278, 9.278]
      epsilon: [0.01110518, 0.01110518, 0.01110518]
      k: [10.45112, 10.45112, 10.45112]
      b0: [1.15, 0.32, 0.65]
      beta1: [17.85182, 17.85182, 17.85182]
      beta2: [7.511545, 10.62293, 10.62293]
      beta3: [3.961976, 6.663222, 6.663222]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.2269419, 0.2269419, 0.2269419]
        delta_beta2_scale: [0.09549072, 0.1350444, 0.1350444]
        delta_beta3_scale: [0.05036672, 0.08470635, 0.08470635]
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
    controller_type: feso_smc_ro
    gain_table: front10r_a100
    position:
      observer_order: reduced
      c: [3.567815, 3.567815, 0.08928051]
      epsilon: [0.1428255, 0.1428255, 0.1092991]
      k: [0.4366971, 0.4366971, 2.067158]
      b0: [2.41, 0.79, 0.92]
      beta1: [1.022381, 1.022381, 6.849345]
      beta2: [0.03484212, 0.03484212, 1.563784]
      beta3: [0.001251627, 0.001251627, 0.3763423]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.02654709, 0.02654709, 0.07326183]
        delta_beta2_scale: [0.000904708, 0.000904708, 0.01672651]
        delta_beta3_scale: [3.249966e-05, 3.249966e-05, 0.004025423]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      acceleration_source: measured
      observer_order: reduced
      acceleration_filter_s: 0.009067013
      jerk_feed_forward: true
      c: [2.905141, 2.905141, 1.441423]
      epsilon: [0.3167932, 0.3167932, 0.1749841]
      k: [1.472593, 1.472593, 29.69094]
      b0: [7.21, 9.35, 1.27]
      beta1: [77.53445, 77.53445, 9.304099]
      beta2: [200.3864, 200.3864, 2.88554]
      beta3: [545.9092, 545.9092, 0.9433193]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.2405604, 0.2405604, 4.974524]
        delta_beta2_scale: [0.621724, 0.621724, 1.54278]
        delta_beta3_scale: [1.693751, 1.693751, 0.5043544]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
