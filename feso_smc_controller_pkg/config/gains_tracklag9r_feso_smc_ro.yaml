# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc_ro-realistic-track_lag_judged_active_realistic-s0
# storage: sqlite:///results/tune22g/gains_feso_smc_ro_realistic.optuna.db
# trial: 412
# cost: 1.7211545061318296
# cost_terms: {"activity": 0.37387439038110926, "att_max": 0.40154311243660235, "att_rms": 0.2177286511117078, "divergence": 0.0, "limit": 0.0, "pos_max": 0.6299056743176541, "pos_rms": 0.09810267788475598}
# raw_terms: {"activity": 1.8693719519055463, "activity_available": true, "att_max": 4.108734097500723, "att_rms": 0.9187005652497833, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.031495283715882706, "pos_rms": 0.009810267788475595}
# controller: feso_smc_ro
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_realistic.yaml (sha1 df23b5f84405)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 800
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.acceleration_filter": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 1.0707472055799307, "attitude.epsilon": 1.0124472750627747, "attitude.fuzzy": 0.2509561769115451, "attitude.k": 0.5081823120684498, "attitude.observer": 2.8934217615282414, "position.c.h": 1.1213169820510593, "position.c.v": 0.7498245522011923, "position.epsilon.h": 0.6257942446359688, "position.epsilon.v": 0.30146674227688164, "position.fuzzy.h": 3.0082527937747208, "position.fuzzy.v": 0.7196501175410985, "position.k.h": 1.4571683382477718, "position.k.v": 0.5103754929511033, "position.observer.h": 0.2650107703513349, "position.observer.v": 1.5259465138622557, "velocity.acceleration_filter": 1.673145236483745, "velocity.c.h": 0.4926811766285745, "velocity.c.v": 3.163479622889087, "velocity.epsilon.h": 0.3760017923010826, "velocity.epsilon.v": 3.3526643894609527, "velocity.fuzzy.h": 3.2514830569242097, "velocity.fuzzy.v": 0.5493094023379144, "velocity.k.h": 1.619237534982153, "velocity.k.v": 0.5884599655189946, "velocity.observer.h": 1.165942541409607, "velocity.observer.v": 0.38044394878508203}
# base_gains: /work/wt22g/feso_smc_controller_pkg/config/gains_tracklag8r_feso_smc_ro.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 90683a7-dirty
# search_space_rule: per_axis_filter
# exported: best of the 452 finished trials, written at 2026-12-25 01:30 UTC by --export-best without running a trial (1 asked but unfinished then: ignored)
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 800
# trials_done: 452
# converged: False: best 1.72115 after 452 trials, 1.7748 after 302 (3.023 %)
# cut: the study (started 00:37 UTC by the session's lead, nice 0) was still running at the session's deadline for studies; its best finished trial exported at 01:30 UTC with --export-best without stopping it (load average 30-53 on this 2-core machine from three sessions' studies, campaigns and builds); not converged (still improving, above); the training set's file then was commit 4435e36's (its sha1 above: base_gains tracklag8r, the same base, runs and cost as the per-type mapping gives this type since)
# shipped as gain set tracklag9r by `scripts/tune_study.py ship-cascade` from results/tune22g/gains_feso_smc_ro_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_ro
    gain_table: tracklag9r
    attitude:
      observer_order: reduced
      c: [12.46201, 12.46201, 12.46201]
      epsilon: [0.009318479, 0.009318479, 0.009318479]
      k: [8.641564, 8.641564, 8.641564]
      b0: [1.15, 0.32, 0.65]
      beta1: [13.15249, 13.15249, 13.15249]
      beta2: [4.077371, 5.766273, 5.766273]
      beta3: [1.584485, 2.664776, 2.664776]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.05189252, 0.05189252, 0.05189252]
        delta_beta2_scale: [0.01608706, 0.02275056, 0.02275056]
        delta_beta3_scale: [0.006251507, 0.01051373, 0.01051373]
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
    gain_table: tracklag9r
    position:
      observer_order: reduced
      c: [1.703795, 1.703795, 0.1934484]
      epsilon: [0.04644015, 0.04644015, 0.02604477]
      k: [1.182788, 1.182788, 0.32895]
      b0: [2.41, 0.79, 0.92]
      beta1: [0.8544867, 0.8544867, 14.89813]
      beta2: [0.02433824, 0.02433824, 7.398472]
      beta3: [0.0007307216, 0.0007307216, 3.872852]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.05081784, 0.05081784, 0.09018742]
        delta_beta2_scale: [0.001447438, 0.001447438, 0.04478741]
        delta_beta3_scale: [4.345728e-05, 4.345728e-05, 0.02344471]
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
      acceleration_filter_s: 0.01019996
      jerk_feed_forward: true
      c: [1.304339, 1.304339, 12.10948]
      epsilon: [0.1004089, 0.1004089, 0.2081129]
      k: [1.220861, 1.220861, 14.65139]
      b0: [7.21, 9.35, 1.27]
      beta1: [34.88703, 34.88703, 2.740937]
      beta2: [40.57016, 40.57016, 0.2504244]
      beta3: [49.73111, 49.73111, 0.02411754]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.1255214, 0.1255214, 0.2328218]
        delta_beta2_scale: [0.145969, 0.145969, 0.02127164]
        delta_beta3_scale: [0.1789294, 0.1789294, 0.002048602]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
