# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc_ro-realistic-track_lag_judged_active_conv_realistic-s0
# storage: sqlite:///results/tune13/gains_feso_smc_ro_realistic.optuna.db
# trial: 392
# cost: 1.5925984020102892
# cost_terms: {"activity": 0.25074136933456054, "att_max": 0.36691827163287216, "att_rms": 0.20187692100306678, "divergence": 0.0, "limit": 0.0, "pos_max": 0.6628929870847168, "pos_rms": 0.1101688529550728}
# raw_terms: {"activity": 1.2537068466728025, "activity_available": true, "att_max": 3.8174791482858144, "att_rms": 0.7848122375161177, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.03314464935423584, "pos_rms": 0.01101688529550728}
# controller: feso_smc_ro
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_conv_realistic.yaml (sha1 052fa22d3a26)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 400
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.acceleration_filter": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 0.3739043985333717, "attitude.epsilon": 1.4883503919548982, "attitude.fuzzy": 0.31521368935227023, "attitude.k": 2.1849539219091536, "attitude.observer": 1.0632095323190212, "position.c.h": 0.8822549298268803, "position.c.v": 0.40633143251109033, "position.epsilon.h": 0.3731105351660721, "position.epsilon.v": 3.980418548860449, "position.fuzzy.h": 0.4168285321772027, "position.fuzzy.v": 3.8116713231093926, "position.k.h": 0.9888106052970972, "position.k.v": 1.814545002571043, "position.observer.h": 0.28524525641973036, "position.observer.v": 0.5919814091220585, "velocity.acceleration_filter": 1.2846764790916212, "velocity.c.h": 1.1775337551472744, "velocity.c.v": 0.4494032131717332, "velocity.epsilon.h": 0.2863896248463077, "velocity.epsilon.v": 3.0245426714912442, "velocity.fuzzy.h": 3.5588309695898186, "velocity.fuzzy.v": 0.250510743567145, "velocity.k.h": 1.9010247990900917, "velocity.k.v": 0.5049394620569855, "velocity.observer.h": 0.8423985698827063, "velocity.observer.v": 1.094450033972179}
# base_gains: /work/main/feso_smc_controller_pkg/config/gains_tracklag12r_feso_smc_ro.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 05f1e5e-dirty
# search_space_rule: per_axis_filter
# exported: trial 392 (not the study's best: trial 323, cost 1.57201) of the 400 finished trials, written at 2026-12-25 10:05 UTC by --export-best without running a trial (0 asked but unfinished then: ignored)
# front_point: a front point, not the study's best (issue 22 H): trial 392, position cost 0.773062 (terms pos_rms + pos_max), activity 1.25371 rad/s, training cost 1.5926
# front_level: activity <= 0.52 x the training activity of smc's best trial 493 (2.489 rad/s, study 'smc-realistic-track_lag_judged_active_conv_realistic-s0' in results/tune13/gains_smc_realistic.optuna.db) = 1.29438 rad/s; the least position cost of the 400 finished, non-diverged trials of the 400 there
# shipped as gain set front13r_a052 by `scripts/tune_study.py ship-cascade` from results/front13/gains_front13r_a052_feso_smc_ro.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_ro
    gain_table: front13r_a052
    attitude:
      observer_order: reduced
      c: [4.317347, 4.317347, 4.317347]
      epsilon: [0.01147973, 0.01147973, 0.01147973]
      k: [18.03693, 18.03693, 18.03693]
      b0: [1.15, 0.32, 0.65]
      beta1: [18.73374, 18.73374, 18.73374]
      beta2: [8.272053, 11.69844, 11.69844]
      beta3: [4.578655, 7.700348, 7.700348]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.03404538, 0.03404538, 0.03404538]
        delta_beta2_scale: [0.01503304, 0.02125996, 0.02125996]
        delta_beta3_scale: [0.008320923, 0.01399407, 0.01399407]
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
    gain_table: front13r_a052
    position:
      observer_order: reduced
      c: [1.610631, 1.610631, 0.1188712]
      epsilon: [0.009886814, 0.009886814, 0.09020102]
      k: [1.28285, 1.28285, 0.4552822]
      b0: [2.41, 0.79, 0.92]
      beta1: [0.2738507, 0.2738507, 10.35043]
      beta2: [0.002499806, 0.002499806, 3.571046]
      beta3: [2.405347e-05, 2.405347e-05, 1.298706]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.008228416, 0.008228416, 0.08491043]
        delta_beta2_scale: [7.511188e-05, 7.511188e-05, 0.0292953]
        delta_beta3_scale: [7.227365e-07, 7.227365e-07, 0.01065402]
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
      acceleration_filter_s: 0.02245324
      jerk_feed_forward: true
      c: [1.010153, 1.010153, 5.806564]
      epsilon: [0.02123801, 0.02123801, 0.6913128]
      k: [1.171552, 1.171552, 7.259919]
      b0: [7.21, 9.35, 1.27]
      beta1: [24.10048, 24.10048, 2.894128]
      beta2: [19.3611, 19.3611, 0.2791991]
      beta3: [16.39507, 16.39507, 0.02839154]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.3083219, 0.3083219, 0.05203336]
        delta_beta2_scale: [0.2476903, 0.2476903, 0.005019704]
        delta_beta3_scale: [0.2097451, 0.2097451, 0.00051045]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
