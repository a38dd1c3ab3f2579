# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: eso_smc-realistic-track_realistic-s0
# storage: sqlite:////work/wt22b/results/tune22/gains_eso_smc_realistic.optuna.db
# trial: 738
# cost: 6.596744457680065
# cost_terms: {"activity": 0.31614442107606977, "att_max": 1.5144934728308614, "att_rms": 0.5751203437149723, "divergence": 0.0, "limit": 0.0, "pos_max": 3.7737911258661905, "pos_rms": 0.41719509419197065}
# raw_terms: {"activity": 6.322888421521395, "activity_available": true, "att_max": 3.028986945661723, "att_rms": 0.5751203437149723, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.18868955629330952, "pos_rms": 0.04171950941919707}
# controller: eso_smc
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_realistic.yaml (sha1 e96730da277d)
# training_runs: ["train_helix_climb_ramp/s0", "train_helix_descend_gust/s0", "train_hover_payload_gust/s0"]
# trials: 800
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 0.5295962194532171, "attitude.epsilon": 1.4886284098043017, "attitude.k": 0.32356322079030775, "attitude.observer": 1.2118353525660759, "position.c.h": 0.37665717251271286, "position.c.v": 0.8323111095360984, "position.epsilon.h": 1.9459353635988026, "position.epsilon.v": 0.2939088335748739, "position.k.h": 3.532153396907521, "position.k.v": 3.901932490101541, "position.observer.h": 3.5145560394690354, "position.observer.v": 3.988185712275512, "velocity.c.h": 1.404009906768089, "velocity.c.v": 0.8809247226813249, "velocity.epsilon.h": 1.2918464620756944, "velocity.epsilon.v": 0.2752883484095574, "velocity.k.h": 1.565539416228263, "velocity.k.v": 3.6101904616453924, "velocity.observer.h": 0.5849797402877659, "velocity.observer.v": 3.7708668077487597}
# base_gains: /work/wt22b/feso_smc_controller_pkg/config/gains_optuna6r_eso_smc.yaml
# cost_weights: {"activity_weight": 0.05, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 856a599-dirty
# search_space_rule: per_axis
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 120, at most 800
# trials_done: 800
# converged: False: best 6.59674 after 800 trials, 6.89864 after 534 (4.376 %)
# shipped as gain set track6r by `scripts/tune_study.py ship-cascade` from results/tune22/gains_eso_smc_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: eso_smc
    gain_table: track6r
    attitude:
      c: [2.584137, 2.584137, 2.584137]
      epsilon: [2.3971, 2.3971, 2.3971]
      k: [6.059229, 6.059229, 6.059229]
      b0: [1.15, 0.32, 0.65]
      beta1: [95.94303, 95.94303, 95.94303]
      beta2: [216.9655, 306.8354, 306.8354]
      beta3: [615.0407, 1034.371, 1034.371]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.9594303, 0.9594303, 0.9594303]
        delta_beta2_scale: [2.169655, 3.068354, 3.068354]
        delta_beta3_scale: [6.150407, 10.34371, 10.34371]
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
    controller_type: eso_smc
    gain_table: track6r
    position:
      c: [0.3909118, 0.3909118, 0.8638099]
      epsilon: [0.02146014, 0.02146014, 0.003241282]
      k: [4.822364, 4.822364, 5.327215]
      b0: [2.41, 0.79, 0.92]
      beta1: [9.851772, 9.851772, 11.17942]
      beta2: [3.235247, 3.235247, 4.165981]
      beta3: [1.1199, 1.1199, 1.636417]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.09851772, 0.09851772, 0.1117942]
        delta_beta2_scale: [0.03235247, 0.03235247, 0.04165981]
        delta_beta3_scale: [0.011199, 0.011199, 0.01636417]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [1.14339, 1.14339, 0.7174026]
      epsilon: [0.04891562, 0.04891562, 0.01042376]
      k: [12.48045, 12.48045, 28.78037]
      b0: [7.21, 9.35, 1.27]
      beta1: [5.346923, 5.346923, 34.46707]
      beta2: [0.9529861, 0.9529861, 39.59928]
      beta3: [0.1790392, 0.1790392, 47.9567]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.05346923, 0.05346923, 0.3446707]
        delta_beta2_scale: [0.009529861, 0.009529861, 0.3959928]
        delta_beta3_scale: [0.001790392, 0.001790392, 0.479567]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
