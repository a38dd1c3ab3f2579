# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: feso_smc_ro-realistic_ap-track_realistic_ap-s0
# storage: sqlite:///results/tune26/gains_feso_smc_ro_realistic_ap.optuna.db
# trial: 595
# cost: 23.98478654371911
# cost_terms: {"activity": 0.04632135114749469, "att_max": 11.027263615433437, "att_rms": 4.3389364819184335, "divergence": 0.0, "limit": 0.0, "pos_max": 7.476576887795682, "pos_rms": 1.0956882074240597}
# raw_terms: {"activity": 0.9264270229498937, "activity_available": true, "att_max": 22.054527230866874, "att_rms": 4.3389364819184335, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.3738288443897841, "pos_rms": 0.10956882074240595}
# controller: feso_smc_ro
# profile: realistic_ap
# training_set: heli_sim_pkg/campaigns/train/track_realistic_ap.yaml (sha1 3956e950555f)
# training_runs: ["train_helix_climb_ramp_ap/s0", "train_helix_descend_gust_ap/s0", "train_hover_payload_gust_ap/s0"]
# trials: 624
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.fuzzy": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.fuzzy.h": [0.25, 4.0], "position.fuzzy.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.fuzzy.h": [0.25, 4.0], "velocity.fuzzy.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 0.33929596450211846, "attitude.epsilon": 0.29861216045788674, "attitude.fuzzy": 3.4685730759907805, "attitude.k": 2.29494757924677, "attitude.observer": 0.37987857482420806, "position.c.h": 0.25131488916346856, "position.c.v": 3.1035194809152937, "position.epsilon.h": 0.613796007748524, "position.epsilon.v": 0.29958136562210774, "position.fuzzy.h": 1.183894948483603, "position.fuzzy.v": 0.295175763981925, "position.k.h": 0.5598937695947096, "position.k.v": 0.4605278123488931, "position.observer.h": 0.2932082092276293, "position.observer.v": 3.5637644357439213, "velocity.c.h": 0.5004145336216862, "velocity.c.v": 0.48878407638038285, "velocity.epsilon.h": 2.885201732092765, "velocity.epsilon.v": 1.007392761175433, "velocity.fuzzy.h": 3.26298827530153, "velocity.fuzzy.v": 3.264034560118625, "velocity.k.h": 0.3514891701710196, "velocity.k.v": 0.35235007275111874, "velocity.observer.h": 3.8451115673856786, "velocity.observer.v": 0.4857510089812122}
# base_gains: /work/wt26b/feso_smc_controller_pkg/config/gains_track6rap_feso_smc_ro.yaml
# cost_weights: {"activity_weight": 0.05, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 65ee621-dirty
# search_space_rule: per_axis
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 624
# trials_done: 627
# converged: False: best 23.9848 after 627 trials, 25.7411 after 418 (6.823 %)
# shipped as gain set trackap6r by `scripts/tune_study.py ship-cascade` from results/tune26/gains_feso_smc_ro_realistic_ap.yaml
# CUT at 627 trials for the session's time (issue 26, 2026-12-24, stopped at 19:43 UTC, nice 19 beside other sessions' studies, serial; the study definition unchanged): NOT converged, the stop rule not met (6.8 % better than after trial 418: still improving); the rule's maximum was 800 (the `trials` / `at most 624` above are the --trials of the command that wrote this file at the cut, not the study's budget); a rerun to the rule (2026-12-25 00:48-01:45 UTC, its storage in results/tune26d) reproduced the first trials and was stopped at 320: this file stays the 627-trial best (docs/plant.md, "Tuning on it")
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_ro
    gain_table: trackap6r
    attitude:
      observer_order: reduced
      c: [4.753859, 4.753859, 4.753859]
      epsilon: [0.00306265, 0.00306265, 0.00306265]
      k: [30.3211, 30.3211, 30.3211]
      b0: [1.15, 0.32, 0.65]
      beta1: [1.032054, 1.032054, 1.032054]
      beta2: [0.02510549, 0.03550452, 0.03550452]
      beta3: [0.0007655455, 0.001287489, 0.001287489]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.04824695, 0.04824695, 0.04824695]
        delta_beta2_scale: [0.001173643, 0.001659783, 0.001659783]
        delta_beta3_scale: [3.578808e-05, 6.018814e-05, 6.018814e-05]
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
    controller_type: feso_smc_ro
    gain_table: trackap6r
    position:
      observer_order: reduced
      c: [0.2717609, 0.2717609, 0.6389138]
      epsilon: [0.004749787, 0.004749787, 0.01195548]
      k: [0.5612146, 0.5612146, 0.08983074]
      b0: [2.41, 0.79, 0.92]
      beta1: [1.298188, 1.298188, 13.66822]
      beta2: [0.0561764, 0.0561764, 6.227334]
      beta3: [0.002562412, 0.002562412, 2.99069]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.008710482, 0.008710482, 0.08988353]
        delta_beta2_scale: [0.0003769281, 0.0003769281, 0.04095156]
        delta_beta3_scale: [1.719307e-05, 1.719307e-05, 0.01966707]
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
      acceleration_filter_s: 0.02
      c: [2.002333, 2.002333, 1.991161]
      epsilon: [0.3524109, 0.3524109, 0.05894257]
      k: [0.3442872, 0.3442872, 1.960926]
      b0: [7.21, 9.35, 1.27]
      beta1: [22.90534, 22.90534, 8.277469]
      beta2: [17.48848, 17.48848, 2.283882]
      beta3: [14.07493, 14.07493, 0.6642455]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.1590128, 0.1590128, 0.1500128]
        delta_beta2_scale: [0.121408, 0.121408, 0.04139086]
        delta_beta3_scale: [0.09771058, 0.09771058, 0.01203814]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.09645602475988953, output_to_blade_pitch: 0.009236861382093987}
