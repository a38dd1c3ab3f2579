# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc-realistic-track_lag_judged_active_realistic-s0
# storage: sqlite:///results/tune22g/gains_feso_smc_realistic.optuna.db
# trial: 98
# cost: 6.188271252193108
# cost_terms: {"activity": 0.2732444200232318, "att_max": 0.4467564166429359, "att_rms": 0.26832853139261886, "divergence": 0.0, "limit": 0.0, "pos_max": 4.500431567224942, "pos_rms": 0.6995103169093789}
# raw_terms: {"activity": 1.366222100116159, "activity_available": true, "att_max": 4.9845982679151986, "att_rms": 1.128087579343348, "diverged_runs": 0, "limit": 0.0010710460549803642, "pos_max": 0.22502157836124714, "pos_rms": 0.0699510316909379}
# controller: feso_smc
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_realistic.yaml (sha1 ad348f6d4f0a)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 800
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 0.3223553391703496, "attitude.epsilon": 1.659248403953325, "attitude.fuzzy": 0.7390151814125557, "attitude.k": 0.5538074491965377, "attitude.observer": 1.9938564149448554, "position.c.h": 2.839867000754177, "position.c.v": 0.2528627922054138, "position.epsilon.h": 0.277714270786564, "position.epsilon.v": 3.0753729312254294, "position.fuzzy.h": 0.3557068035544696, "position.fuzzy.v": 0.4778116774781205, "position.k.h": 0.6810932949391667, "position.k.v": 1.9709443957484358, "position.observer.h": 0.8693855612815803, "position.observer.v": 0.4852687988339968, "velocity.c.h": 1.2330899907038542, "velocity.c.v": 0.6977662842772292, "velocity.epsilon.h": 3.6262559683956144, "velocity.epsilon.v": 1.8894218704888945, "velocity.fuzzy.h": 2.9232227349342574, "velocity.fuzzy.v": 1.6002902879152467, "velocity.k.h": 2.166214246167878, "velocity.k.v": 1.81544676404833, "velocity.observer.h": 1.225019448754894, "velocity.observer.v": 3.0645547896664884}
# base_gains: /work/wt22g/feso_smc_controller_pkg/config/gains_track6r_feso_smc.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 90683a7-dirty
# search_space_rule: per_axis_filter
# exported: best of the 100 finished trials, written at 2026-12-25 01:30 UTC by --export-best without running a trial (4 asked but unfinished then: ignored)
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 800
# trials_done: 100
# converged: False: best 6.18827 after 100 trials, 8.40685 after 67 (26.390 %; fewer than the rule's 400 trials)
# cut: started 2026-12-25 00:55-00:57 UTC (nice 5, --workers 2, beside the smc and feso_smc_ro studies) and stopped by hand at 01:29 UTC, the session's deadline for studies (the verdict's campaigns had to start), far below the 400-trial minimum of the stop rule above (load average 30-53 on this 2-core machine from three sessions' studies, campaigns and builds: 15-60 s a trial); its converged line judges the trials done; exported with --export-best (docs/results.md, issue 22 G)
# shipped as gain set tracklag9r by `scripts/tune_study.py ship-cascade` from results/tune22g/gains_feso_smc_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc
    gain_table: tracklag9r
    attitude:
      c: [6.152767, 6.152767, 6.152767]
      epsilon: [0.7211973, 0.7211973, 0.7211973]
      k: [2.118697, 2.118697, 2.118697]
      b0: [1.15, 0.32, 0.65]
      beta1: [144.3111, 144.3111, 144.3111]
      beta2: [490.8668, 694.1903, 694.1903]
      beta3: [2092.972, 3519.945, 3519.945]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [1.706477, 1.706477, 1.706477]
        delta_beta2_scale: [5.804496, 8.208796, 8.208796]
        delta_beta3_scale: [24.74938, 41.62333, 41.62333]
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
      c: [0.7684291, 0.7684291, 0.2752664]
      epsilon: [0.009868146, 0.009868146, 0.1032825]
      k: [0.5690814, 0.5690814, 0.6182644]
      b0: [2.41, 0.79, 0.92]
      beta1: [4.557203, 4.557203, 3.658905]
      beta2: [0.6922699, 0.6922699, 0.4462529]
      beta3: [0.1108489, 0.1108489, 0.05737065]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.01259095, 0.01259095, 0.008557191]
        delta_beta2_scale: [0.001912651, 0.001912651, 0.001043664]
        delta_beta3_scale: [0.0003062609, 0.0003062609, 0.0001341744]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [0.5911482, 0.5911482, 0.2228603]
      epsilon: [0.1105494, 0.1105494, 0.03880419]
      k: [9.41024, 9.41024, 7.449751]
      b0: [7.21, 9.35, 1.27]
      beta1: [9.905856, 9.905856, 90.39462]
      beta2: [3.270866, 3.270866, 272.3729]
      beta3: [1.138446, 1.138446, 865.0957]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.1738935, 0.1738935, 0.5077623]
        delta_beta2_scale: [0.05741879, 0.05741879, 1.529966]
        delta_beta3_scale: [0.01998499, 0.01998499, 4.859395]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
