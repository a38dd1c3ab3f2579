# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc_ro-realistic-track_lag_judged_active_realistic-s0
# storage: sqlite:///results/front22h/gains_feso_smc_ro_realistic.optuna.db
# trial: 707
# cost: 1.6637861628583384
# cost_terms: {"activity": 0.2945218852368852, "att_max": 0.4102466556505858, "att_rms": 0.21874926564183594, "divergence": 0.0, "limit": 0.0, "pos_max": 0.6348795940728996, "pos_rms": 0.10538876225613171}
# raw_terms: {"activity": 1.4726094261844258, "activity_available": true, "att_max": 4.275622562769247, "att_rms": 0.972952761022305, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.03174397970364498, "pos_rms": 0.010538876225613173}
# controller: feso_smc_ro
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_realistic.yaml (sha1 df23b5f84405), the text of commit 4435e36 (the study was made with it; read from a copy)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 732
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.acceleration_filter": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 0.9187217515271462, "attitude.epsilon": 1.2501109299725996, "attitude.fuzzy": 0.42668359293237973, "attitude.k": 0.47118338551630606, "attitude.observer": 3.878646890236162, "position.c.h": 1.2055282644056216, "position.c.v": 1.1450585464720007, "position.epsilon.h": 0.5592659885604673, "position.epsilon.v": 0.2636407616623386, "position.fuzzy.h": 2.7537155267909283, "position.fuzzy.v": 0.9816581135576219, "position.k.h": 1.2122713108754204, "position.k.v": 0.48446168275916596, "position.observer.h": 0.2582748060658846, "position.observer.v": 1.575848796026722, "velocity.acceleration_filter": 1.5564782412709341, "velocity.c.h": 0.462112454750736, "velocity.c.v": 3.80206840880818, "velocity.epsilon.h": 0.2766176114041234, "velocity.epsilon.v": 2.665882869738531, "velocity.fuzzy.h": 2.6622520631586557, "velocity.fuzzy.v": 0.6276993576465041, "velocity.k.h": 1.1652625945536732, "velocity.k.v": 0.541091656554198, "velocity.observer.h": 0.9502538486404961, "velocity.observer.v": 0.3679131605202424}
# base_gains: /work/wt22h/feso_smc_controller_pkg/config/gains_tracklag8r_feso_smc_ro.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: afb797f-dirty
# search_space_rule: per_axis_filter
# exported: trial 707 (not the study's best: trial 672, cost 1.64387) of the 728 finished trials, written at 2026-12-25 03:35 UTC by --export-best without running a trial (4 asked but unfinished then: ignored)
# front_point: a front point, not the study's best (issue 22 H): trial 707, position cost 0.740268 (terms pos_rms + pos_max), activity 1.47261 rad/s, training cost 1.66379
# front_level: activity <= 0.7 x the training activity of smc's trial 477 (2.194 rad/s, study 'smc-realistic-track_lag_judged_active_realistic-s0' in results/front22h/gains_smc_realistic.optuna.db) = 1.5361 rad/s; the least position cost of the 728 finished, non-diverged trials of the 732 there
# shipped as gain set front9r_a070 by `scripts/tune_study.py ship-cascade` from results/front22h/exp/gains_front9r_a070_feso_smc_ro.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_ro
    gain_table: front9r_a070
    attitude:
      observer_order: reduced
      c: [10.69264, 10.69264, 10.69264]
      epsilon: [0.01150591, 0.01150591, 0.01150591]
      k: [8.012403, 8.012403, 8.012403]
      b0: [1.15, 0.32, 0.65]
      beta1: [17.63098, 17.63098, 17.63098]
      beta2: [7.326848, 10.36173, 10.36173]
      beta3: [3.81675, 6.418982, 6.418982]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.1182718, 0.1182718, 0.1182718]
        delta_beta2_scale: [0.04914981, 0.06950838, 0.06950838]
        delta_beta3_scale: [0.02560343, 0.04305967, 0.04305967]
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
    gain_table: front9r_a070
    position:
      observer_order: reduced
      c: [1.831751, 1.831751, 0.2954154]
      epsilon: [0.04150309, 0.04150309, 0.02277685]
      k: [0.984004, 0.984004, 0.3122479]
      b0: [2.41, 0.79, 0.92]
      beta1: [0.8327676, 0.8327676, 15.38533]
      beta2: [0.02311672, 0.02311672, 7.890282]
      beta3: [0.0006764061, 0.0006764061, 4.265369]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.0453356, 0.0453356, 0.1270457]
        delta_beta2_scale: [0.001258467, 0.001258467, 0.06515462]
        delta_beta3_scale: [3.682332e-05, 3.682332e-05, 0.03522163]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      observer_order: reduced
      acceleration_filter_s: 0.009488727
      jerk_feed_forward: true
      c: [1.223411, 1.223411, 14.55394]
      epsilon: [0.07386896, 0.07386896, 0.1654817]
      k: [0.8785761, 0.8785761, 13.47202]
      b0: [7.21, 9.35, 1.27]
      beta1: [28.43325, 28.43325, 2.650658]
      beta2: [26.94832, 26.94832, 0.2341995]
      beta3: [26.92252, 26.92252, 0.02181207]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.08376217, 0.08376217, 0.2572841]
        delta_beta2_scale: [0.07938772, 0.07938772, 0.02273238]
        delta_beta3_scale: [0.07931163, 0.07931163, 0.002117172]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
