# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc-realistic-track_realistic-s0
# storage: sqlite:////work/wt22b/results/tune22/gains_feso_smc_realistic.optuna.db
# trial: 176
# cost: 16.530475017783935
# cost_terms: {"activity": 0.02811102785515302, "att_max": 1.3661986881558774, "att_rms": 0.4542745272663399, "divergence": 0.0, "limit": 0.0, "pos_max": 12.995080299803037, "pos_rms": 1.6868104747035293}
# raw_terms: {"activity": 0.5622205571030604, "activity_available": true, "att_max": 2.732397376311755, "att_rms": 0.4542745272663399, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.649754014990152, "pos_rms": 0.1686810474703529}
# controller: feso_smc
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_realistic.yaml (sha1 e96730da277d)
# training_runs: ["train_helix_climb_ramp/s0", "train_helix_descend_gust/s0", "train_hover_payload_gust/s0"]
# trials: 800
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 1.2570506077994688, "attitude.epsilon": 0.8611482899985698, "attitude.fuzzy": 1.0383079514952716, "attitude.k": 1.3516938126309326, "attitude.observer": 1.2270372971199734, "position.c.h": 0.899989326672255, "position.c.v": 3.620761563445461, "position.epsilon.h": 1.6915405011911735, "position.epsilon.v": 1.5987257332471985, "position.fuzzy.h": 0.4618772696831495, "position.fuzzy.v": 0.29105940504978794, "position.k.h": 0.7975702626175492, "position.k.v": 0.2994339709975978, "position.observer.h": 2.519982302915449, "position.observer.v": 3.6247690418262333, "velocity.c.h": 0.7078738972953449, "velocity.c.v": 0.47160342406977135, "velocity.epsilon.h": 2.9595098399097046, "velocity.epsilon.v": 1.9937541666297993, "velocity.fuzzy.h": 1.9446349935708847, "velocity.fuzzy.v": 1.1366531629840637, "velocity.k.h": 3.856115583900863, "velocity.k.v": 3.6425784937304284, "velocity.observer.h": 1.0524818576494064, "velocity.observer.v": 3.839200215900026}
# base_gains: /work/wt22b/feso_smc_controller_pkg/config/gains_optuna6r_feso_smc.yaml
# cost_weights: {"activity_weight": 0.05, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 5f614b2-dirty
# search_space_rule: per_axis
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 120, at most 800
# trials_done: 268
# converged: True: best 16.5305 after 268 trials, 16.5305 after 179 (0.000 %)
# shipped as gain set track6r by `scripts/tune_study.py ship-cascade` from results/tune22/gains_feso_smc_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc
    gain_table: track6r
    attitude:
      c: [19.08691, 19.08691, 19.08691]
      epsilon: [0.434653, 0.434653, 0.434653]
      k: [3.825692, 3.825692, 3.825692]
      b0: [1.15, 0.32, 0.65]
      beta1: [72.37789, 72.37789, 72.37789]
      beta2: [123.4741, 174.6187, 174.6187]
      beta3: [264.0473, 444.0729, 444.0729]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [1.158119, 1.158119, 1.158119]
        delta_beta2_scale: [1.975711, 2.794077, 2.794077]
        delta_beta3_scale: [4.225026, 7.105618, 7.105618]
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
    gain_table: track6r
    position:
      c: [0.2705863, 0.2705863, 1.0886]
      epsilon: [0.03553345, 0.03553345, 0.03358373]
      k: [0.835541, 0.835541, 0.3136894]
      b0: [2.41, 0.79, 0.92]
      beta1: [5.241866, 5.241866, 7.539955]
      beta2: [0.9159053, 0.9159053, 1.895031]
      beta3: [0.1686918, 0.1686918, 0.502045]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.04071495, 0.04071495, 0.03690558]
        delta_beta2_scale: [0.007114079, 0.007114079, 0.009275542]
        delta_beta3_scale: [0.001310274, 0.001310274, 0.002457343]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [0.4794039, 0.4794039, 0.319391]
      epsilon: [0.03048582, 0.03048582, 0.0205376]
      k: [4.344095, 4.344095, 4.103536]
      b0: [7.21, 9.35, 1.27]
      beta1: [8.086285, 8.086285, 29.49682]
      beta2: [2.1796, 2.1796, 29.00208]
      beta3: [0.619275, 0.619275, 30.05813]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.04855997, 0.04855997, 0.1035367]
        delta_beta2_scale: [0.01308899, 0.01308899, 0.1018001]
        delta_beta3_scale: [0.003718887, 0.003718887, 0.105507]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
