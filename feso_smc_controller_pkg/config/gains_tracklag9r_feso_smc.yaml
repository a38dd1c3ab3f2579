# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc-realistic-track_lag_judged_active_realistic-s0
# storage: sqlite:///results/tune22g/gains_feso_smc_realistic.optuna.db
# trial: 156
# cost: 5.334626998488641
# cost_terms: {"activity": 0.34739620614089095, "att_max": 0.4630355438866665, "att_rms": 0.2707452273472166, "divergence": 0.0, "limit": 0.0, "pos_max": 3.6809532214064884, "pos_rms": 0.5724967997073795}
# raw_terms: {"activity": 1.7369810307044546, "activity_available": true, "att_max": 5.598196775454838, "att_rms": 1.3787417273439246, "diverged_runs": 0, "limit": 0.0005100219309430305, "pos_max": 0.1840476610703244, "pos_rms": 0.057249679970737946}
# controller: feso_smc
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_realistic.yaml (sha1 ad348f6d4f0a)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 800
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 0.2794729587362288, "attitude.epsilon": 2.2630629388432677, "attitude.fuzzy": 0.7070478249111817, "attitude.k": 0.559925222346383, "attitude.observer": 2.0052495609168295, "position.c.h": 2.343015352416302, "position.c.v": 0.2956759814650361, "position.epsilon.h": 0.2900558477220463, "position.epsilon.v": 2.9047165280863063, "position.fuzzy.h": 0.25587458576373756, "position.fuzzy.v": 0.5027352450156595, "position.k.h": 0.4058437620700816, "position.k.v": 1.2216927496498813, "position.observer.h": 1.1805988486981085, "position.observer.v": 0.4010111278381708, "velocity.c.h": 0.6612929480565077, "velocity.c.v": 0.8877129552299824, "velocity.epsilon.h": 3.3390793164860764, "velocity.epsilon.v": 0.6465203321878795, "velocity.fuzzy.h": 1.8099029158791453, "velocity.fuzzy.v": 0.6536355062367206, "velocity.k.h": 3.9025281450698706, "velocity.k.v": 3.240601379017619, "velocity.observer.h": 1.4538680670844129, "velocity.observer.v": 2.8859008379546442}
# base_gains: /work/wt22g/feso_smc_controller_pkg/config/gains_track6r_feso_smc.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 61868b4
# search_space_rule: per_axis_filter
# exported: best of the 172 finished trials, written at 2026-12-25 01:49 UTC by --export-best without running a trial (4 asked but unfinished then: ignored)
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 800
# trials_done: 172
# converged: False: best 5.33463 after 172 trials, 6.18827 after 115 (13.795 %; fewer than the rule's 400 trials)
# cut: started 2026-12-25 00:55-00:57 UTC (nice 5, --workers 2, beside the smc and feso_smc_ro studies), stopped by hand at 01:20-01:29, resumed at 01:34 (the same command: its trials are the uninterrupted study's) and stopped by hand at 01:49 UTC, the session's deadline for studies (the verdict's campaigns had to run), far below the 400-trial minimum of the stop rule above (load average 30-55 on this 2-core machine from three sessions' studies, campaigns and builds: 15-60 s a trial); its converged line judges the trials done; exported with --export-best (docs/results.md, issue 22 G)
# shipped as gain set tracklag9r by `scripts/tune_study.py ship-cascade` from results/tune22g/gains_feso_smc_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc
    gain_table: tracklag9r
    attitude:
      c: [5.334275, 5.334275, 5.334275]
      epsilon: [0.9836471, 0.9836471, 0.9836471]
      k: [2.142101, 2.142101, 2.142101]
      b0: [1.15, 0.32, 0.65]
      beta1: [145.1357, 145.1357, 145.1357]
      beta2: [496.4925, 702.1463, 702.1463]
      beta3: [2129.056, 3580.631, 3580.631]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [1.64199, 1.64199, 1.64199]
        delta_beta2_scale: [5.61706, 7.943725, 7.943725]
        delta_beta3_scale: [24.08704, 40.50941, 40.50941]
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
    controller_type: feso_smc
    gain_table: tracklag9r
    position:
      c: [0.6339879, 0.6339879, 0.3218729]
      epsilon: [0.01030668, 0.01030668, 0.09755122]
      k: [0.3390991, 0.3390991, 0.3832321]
      b0: [2.41, 0.79, 0.92]
      beta1: [6.188541, 6.188541, 3.023606]
      beta2: [1.276601, 1.276601, 0.3047398]
      beta3: [0.2775882, 0.2775882, 0.03237516]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.01229938, 0.01229938, 0.007440255]
        delta_beta2_scale: [0.002537176, 0.002537176, 0.0007498794]
        delta_beta3_scale: [0.0005516915, 0.0005516915, 7.966624e-05]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [0.3170264, 0.3170264, 0.2835275]
      epsilon: [0.1017946, 0.1017946, 0.01327798]
      k: [16.95295, 16.95295, 13.29792]
      b0: [7.21, 9.35, 1.27]
      beta1: [11.75639, 11.75639, 85.1249]
      beta2: [4.607091, 4.607091, 241.5416]
      beta3: [1.903087, 1.903087, 722.4473]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.1277788, 0.1277788, 0.1953041]
        delta_beta2_scale: [0.0500739, 0.0500739, 0.5541747]
        delta_beta3_scale: [0.02068442, 0.02068442, 1.657529]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
