# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc_ro-realistic-track_lag_judged_active_realistic-s0
# storage: sqlite:///results/front22h/gains_feso_smc_ro_realistic.optuna.db
# trial: 720
# cost: 1.691995718448049
# cost_terms: {"activity": 0.2556946528105033, "att_max": 0.4284426508565522, "att_rms": 0.2442083694407124, "divergence": 0.0, "limit": 0.0, "pos_max": 0.6501090522864699, "pos_rms": 0.11354099305381142}
# raw_terms: {"activity": 1.2784732640525165, "activity_available": true, "att_max": 4.703402933648038, "att_rms": 1.1099357724130285, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.03250545261432349, "pos_rms": 0.011354099305381142}
# controller: feso_smc_ro
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_realistic.yaml (sha1 df23b5f84405), the text of commit 4435e36 (the study was made with it; read from a copy)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 732
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.acceleration_filter": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 0.7713621469374606, "attitude.epsilon": 1.260565816462604, "attitude.fuzzy": 0.369123769032388, "attitude.k": 0.4947917469561564, "attitude.observer": 3.7599260346336423, "position.c.h": 0.8625252762616773, "position.c.v": 1.1815405921380433, "position.epsilon.h": 0.42055850544952744, "position.epsilon.v": 0.402516056579591, "position.fuzzy.h": 3.378914927869527, "position.fuzzy.v": 0.5808045333045706, "position.k.h": 1.4343316427459447, "position.k.v": 0.37143901482810904, "position.observer.h": 0.2840105148383421, "position.observer.v": 1.4348781564065785, "velocity.acceleration_filter": 1.9398829924833836, "velocity.c.h": 0.4368835577391333, "velocity.c.v": 3.3647949646625324, "velocity.epsilon.h": 0.37568010947110253, "velocity.epsilon.v": 3.8014522997995006, "velocity.fuzzy.h": 3.364461802119869, "velocity.fuzzy.v": 0.34873876635718093, "velocity.k.h": 1.0647062040247182, "velocity.k.v": 0.5663428646384181, "velocity.observer.h": 0.9899717263528628, "velocity.observer.v": 0.4292118510192959}
# base_gains: /work/wt22h/feso_smc_controller_pkg/config/gains_tracklag8r_feso_smc_ro.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: afb797f-dirty
# search_space_rule: per_axis_filter
# exported: trial 720 (not the study's best: trial 672, cost 1.64387) of the 728 finished trials, written at 2026-12-25 03:35 UTC by --export-best without running a trial (4 asked but unfinished then: ignored)
# front_point: a front point, not the study's best (issue 22 H): trial 720, position cost 0.76365 (terms pos_rms + pos_max), activity 1.27847 rad/s, training cost 1.692
# front_level: activity <= 0.6 x the training activity of smc's trial 477 (2.194 rad/s, study 'smc-realistic-track_lag_judged_active_realistic-s0' in results/front22h/gains_smc_realistic.optuna.db) = 1.31666 rad/s; the least position cost of the 728 finished, non-diverged trials of the 732 there
# shipped as gain set front9r_a060 by `scripts/tune_study.py ship-cascade` from results/front22h/exp/gains_front9r_a060_feso_smc_ro.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_ro
    gain_table: front9r_a060
    attitude:
      observer_order: reduced
      c: [8.977583, 8.977583, 8.977583]
      epsilon: [0.01160214, 0.01160214, 0.01160214]
      k: [8.413859, 8.413859, 8.413859]
      b0: [1.15, 0.32, 0.65]
      beta1: [17.09132, 17.09132, 17.09132]
      beta2: [6.88518, 9.737115, 9.737115]
      beta3: [3.476889, 5.847407, 5.847407]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.09918507, 0.09918507, 0.09918507]
        delta_beta2_scale: [0.03995636, 0.05650687, 0.05650687]
        delta_beta3_scale: [0.02017722, 0.0339339, 0.0339339]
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
    gain_table: front9r_a060
    position:
      observer_order: reduced
      c: [1.310572, 1.310572, 0.3048274]
      epsilon: [0.03120962, 0.03120962, 0.03477477]
      k: [1.164251, 1.164251, 0.2394019]
      b0: [2.41, 0.79, 0.92]
      beta1: [0.9157485, 0.9157485, 14.00901]
      beta2: [0.02795316, 0.02795316, 6.541743]
      beta3: [0.0008994243, 0.0008994243, 3.220016]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.06117164, 0.06117164, 0.06844317]
        delta_beta2_scale: [0.001867259, 0.001867259, 0.03196067]
        delta_beta3_scale: [6.008116e-05, 6.008116e-05, 0.01573188]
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
      acceleration_filter_s: 0.01182607
      jerk_feed_forward: true
      c: [1.156619, 1.156619, 12.8801]
      epsilon: [0.100323, 0.100323, 0.2359709]
      k: [0.8027593, 0.8027593, 14.10073]
      b0: [7.21, 9.35, 1.27]
      beta1: [29.62168, 29.62168, 3.092289]
      beta2: [29.24812, 29.24812, 0.3187416]
      beta3: [30.44143, 30.44143, 0.03463188]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.1102802, 0.1102802, 0.1667585]
        delta_beta2_scale: [0.1088895, 0.1088895, 0.01718883]
        delta_beta3_scale: [0.1133321, 0.1133321, 0.0018676]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
