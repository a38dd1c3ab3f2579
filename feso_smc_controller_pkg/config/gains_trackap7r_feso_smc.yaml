# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc-realistic_ap-track_realistic_ap-s0
# storage: sqlite:///results/tune26e/gains_feso_smc_realistic_ap.optuna.db
# trial: 592
# cost: 34.51436995580011
# cost_terms: {"activity": 0.19926302543826296, "att_max": 2.9134606436032584, "att_rms": 1.6535114360891627, "divergence": 0.0, "limit": 0.0, "pos_max": 25.97537937339216, "pos_rms": 3.7727554772772725}
# raw_terms: {"activity": 3.9852605087652586, "activity_available": true, "att_max": 5.826921287206517, "att_rms": 1.6535114360891627, "diverged_runs": 0, "limit": 0.0029751279305010115, "pos_max": 1.298768968669608, "pos_rms": 0.3772755477277273}
# controller: feso_smc
# profile: realistic_ap
# training_set: heli_sim_pkg/campaigns/train/track_realistic_ap.yaml (sha1 3956e950555f)
# training_runs: ["train_helix_climb_ramp_ap/s0", "train_helix_descend_gust_ap/s0", "train_hover_payload_gust_ap/s0"]
# trials: 800
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 2.6568578373259277, "attitude.epsilon": 2.0779424026688313, "attitude.fuzzy": 1.0372059868620056, "attitude.k": 3.9761566217318296, "attitude.observer": 1.0367847660908014, "position.c.h": 3.323888327924361, "position.c.v": 0.29940007771519644, "position.epsilon.h": 2.859701373896567, "position.epsilon.v": 0.5317992778539911, "position.fuzzy.h": 0.2786561140607459, "position.fuzzy.v": 0.3047514562332787, "position.k.h": 0.375939332593329, "position.k.v": 3.28667503903108, "position.observer.h": 0.2617232438532964, "position.observer.v": 0.32247454110901125, "velocity.c.h": 1.0503477997772943, "velocity.c.v": 3.380801007005088, "velocity.epsilon.h": 0.7681868409221557, "velocity.epsilon.v": 0.6046923526939598, "velocity.fuzzy.h": 0.4104281566115871, "velocity.fuzzy.v": 3.828505696744142, "velocity.k.h": 2.4601257200734055, "velocity.k.v": 1.592646518731447, "velocity.observer.h": 0.6483693283859343, "velocity.observer.v": 0.844013847575534}
# base_gains: /work/main/feso_smc_controller_pkg/config/gains_track6rap_feso_smc.yaml
# cost_weights: {"activity_weight": 0.05, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: f7c4307-dirty
# search_space_rule: per_axis
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 800
# trials_done: 800
# converged: False: best 34.5144 after 800 trials, 38.8804 after 534 (11.229 %)
# picked by `scripts/tune_study.py pick` (the lowest training cost on heli_sim_pkg/campaigns/train/track_realistic_ap.yaml, profile realistic_ap, of: results/tune26e/gains_feso_smc_realistic_ap.yaml: 34.5144; feso_smc_controller_pkg/config/gains_trackap6r_feso_smc.yaml: 40.6041): results/tune26e/gains_feso_smc_realistic_ap.yaml
# shipped as gain set trackap7r by `scripts/tune_study.py ship-cascade` from results/tune26e/pick/gains_feso_smc.yaml
attitude_controller:
  ros__parameters:
    controller_type: feso_smc
    gain_table: trackap7r
    attitude:
      c: [50.71121, 50.71121, 50.71121]
      epsilon: [0.9031839, 0.9031839, 0.9031839]
      k: [15.21155, 15.21155, 15.21155]
      b0: [1.15, 0.32, 0.65]
      beta1: [75.04029, 75.04029, 75.04029]
      beta2: [132.7251, 187.7016, 187.7016]
      beta3: [294.2711, 494.903, 494.903]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [1.245394, 1.245394, 1.245394]
        delta_beta2_scale: [2.202753, 3.115162, 3.115162]
        delta_beta3_scale: [4.883826, 8.213583, 8.213583]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      u_min: [-470.9343560998579, -289.6666983268665, -125.04862818607972]
      u_max: [465.6714274293779, 289.6666983268665, 53.856949640448036]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
      output_to_blade_pitch: [0.0003203055173005299, 0.0005178365371870832, 0.003912678455887725]
      trim_rad: [0.0008428725451569419, 0.0, 0.13927507344198878]
position_controller:
  ros__parameters:
    controller_type: feso_smc
    gain_table: trackap7r
    position:
      c: [0.8993986, 0.8993986, 0.3259269]
      epsilon: [0.1016151, 0.1016151, 0.0178598]
      k: [0.3141127, 0.3141127, 1.030995]
      b0: [2.41, 0.79, 0.92]
      beta1: [1.371918, 1.371918, 2.431444]
      beta2: [0.06273865, 0.06273865, 0.197064]
      beta3: [0.003024272, 0.003024272, 0.01683561]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.002969373, 0.002969373, 0.003626881]
        delta_beta2_scale: [0.0001357913, 0.0001357913, 0.0002939517]
        delta_beta3_scale: [6.545721e-06, 6.545721e-06, 2.511296e-05]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [0.5035408, 0.5035408, 1.079797]
      epsilon: [0.02341881, 0.02341881, 0.01241893]
      k: [10.68702, 10.68702, 6.535482]
      b0: [7.21, 9.35, 1.27]
      beta1: [5.242899, 5.242899, 24.89572]
      beta2: [0.9162663, 0.9162663, 20.6599]
      beta3: [0.1687916, 0.1687916, 18.07219]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.01292225, 0.01292225, 0.3345594]
        delta_beta2_scale: [0.002258334, 0.002258334, 0.2776366]
        delta_beta3_scale: [0.0004160231, 0.0004160231, 0.2428618]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.09645602475988953, output_to_blade_pitch: 0.009236861382093987}
