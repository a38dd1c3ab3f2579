# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc_gyro-realistic-track_lag_judged_active_realistic-s0
# storage: sqlite:///results/tune22g9/gains_feso_smc_gyro_realistic.optuna.db
# trial: 692
# cost: 2.0301784830608067
# cost_terms: {"activity": 0.16840784483369303, "att_max": 0.44239902127759323, "att_rms": 0.2544346492860265, "divergence": 0.0, "limit": 0.0, "pos_max": 0.9523683497188953, "pos_rms": 0.21256861794459866}
# raw_terms: {"activity": 0.8420392241684651, "activity_available": true, "att_max": 4.154762267270866, "att_rms": 1.013062621380988, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.04761841748594477, "pos_rms": 0.021256861794459868}
# controller: feso_smc_gyro
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_realistic.yaml (sha1 ad348f6d4f0a)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 2000
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 1.2944946289418051, "attitude.epsilon": 1.8989321045904575, "attitude.fuzzy": 1.2638452444834471, "attitude.k": 0.7873316173548338, "attitude.observer": 1.182376519435151, "position.c.h": 0.9257026877238594, "position.c.v": 2.048645042328502, "position.epsilon.h": 1.6379323552426108, "position.epsilon.v": 0.32742072622361695, "position.fuzzy.h": 2.103658066029581, "position.fuzzy.v": 1.9275187683638355, "position.k.h": 3.6252453099423043, "position.k.v": 2.742466751920197, "position.observer.h": 0.28297472315409916, "position.observer.v": 0.2723261721008984, "velocity.c.h": 3.9341971009732264, "velocity.c.v": 3.103861682502005, "velocity.epsilon.h": 0.5364062074574597, "velocity.epsilon.v": 2.224823490920067, "velocity.fuzzy.h": 0.31146276569674947, "velocity.fuzzy.v": 1.819556124665833, "velocity.k.h": 1.1170393482253997, "velocity.k.v": 3.6655886768694246, "velocity.observer.h": 0.9997546807490766, "velocity.observer.v": 0.7473223734778573}
# base_gains: /work/main/feso_smc_controller_pkg/config/gains_tracklag6r_feso_smc_gyro.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 2c0019b
# search_space_rule: per_axis_filter
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 2000
# trials_done: 700
# converged: True: best 2.03018 after 700 trials, 2.0405 after 467 (0.506 %)
# resumed: the 22 G study of tracklag9r (exported there at 92 trials) resumed 2026-12-25 from 06:24 UTC from a copy of its storage with the same definition (--trials 2000 --until-converged 0.01 --min-trials 400 --seed 0 --batch 4, --workers 1, nice 5-12; beside the stage-2 studies, load 2-5) to the stop rule
# shipped as gain set tracklag12r by `scripts/tune_study.py ship-cascade` from results/tune22g9/gains_feso_smc_gyro_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_gyro
    gain_table: tracklag12r
    attitude:
      c: [10.53414, 10.53414, 10.53414]
      epsilon: [0.02567886, 0.02567886, 0.02567886]
      k: [12.94808, 12.94808, 12.94808]
      b0: [1.15, 0.32, 0.65]
      beta1: [5.817196, 5.817196, 5.817196]
      beta2: [0.797611, 1.127992, 1.127992]
      beta3: [0.1370897, 0.2305564, 0.2305564]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.03110826, 0.03110826, 0.03110826]
        delta_beta2_scale: [0.004265339, 0.0060321, 0.0060321]
        delta_beta3_scale: [0.0007331063, 0.001232933, 0.001232933]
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
    controller_type: feso_smc_gyro
    gain_table: tracklag12r
    position:
      c: [2.495405, 2.495405, 0.2928362]
      epsilon: [0.005033071, 0.005033071, 0.007180435]
      k: [0.8306137, 0.8306137, 1.625275]
      b0: [2.41, 0.79, 0.92]
      beta1: [0.2924731, 0.2924731, 0.03570193]
      beta2: [0.002851348, 0.002851348, 4.248758e-05]
      beta3: [2.930175e-05, 2.930175e-05, 5.329801e-08]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.008433027, 0.008433027, 0.0003927121]
        delta_beta2_scale: [8.221441e-05, 8.221441e-05, 4.673526e-07]
        delta_beta3_scale: [8.448724e-07, 8.448724e-07, 5.862647e-10]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [3.741967, 3.741967, 36.90727]
      epsilon: [0.3267045, 0.3267045, 0.06928472]
      k: [38.85083, 38.85083, 44.5288]
      b0: [7.21, 9.35, 1.27]
      beta1: [17.63824, 17.63824, 55.98048]
      beta2: [10.37025, 10.37025, 104.4604]
      beta3: [6.426908, 6.426908, 205.4689]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.3688454, 0.3688454, 0.4714861]
        delta_beta2_scale: [0.2168597, 0.2168597, 0.8798]
        delta_beta3_scale: [0.1343976, 0.1343976, 1.730526]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
