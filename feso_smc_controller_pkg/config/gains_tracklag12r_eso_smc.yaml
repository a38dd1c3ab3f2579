# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: eso_smc-realistic-track_lag_judged_active_realistic-s0
# storage: sqlite:///results/tune22g9/gains_eso_smc_realistic.optuna.db
# trial: 147
# cost: 3.8943285387290105
# cost_terms: {"activity": 0.27355039034205725, "att_max": 0.43429857401102395, "att_rms": 0.21889336915616503, "divergence": 0.0, "limit": 0.0, "pos_max": 2.6078821314571003, "pos_rms": 0.3597040737626633}
# raw_terms: {"activity": 1.3677519517102859, "activity_available": true, "att_max": 4.806228950029777, "att_rms": 1.079106138653756, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.13039410657285502, "pos_rms": 0.035970407376266327}
# controller: eso_smc
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_lag_judged_active_realistic.yaml (sha1 ad348f6d4f0a)
# training_runs: ["train_helix_climb_ramp+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_climb_ramp+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_hover_payload_gust+flapping_time_constant_s=0.1+attitude_rms_weight=0+attitude_max_weight=0/s0", "train_helix_descend_gust+flapping_time_constant_s=0.025+attitude_rms_weight=0+attitude_max_weight=0/s0", "tuned_attitude_gust/s0"]
# trials: 2000
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 1.7091794495168988, "attitude.epsilon": 0.292741866564931, "attitude.k": 1.8070948036214345, "attitude.observer": 1.4148675513602458, "position.c.h": 3.878387467350437, "position.c.v": 1.0253334886691539, "position.epsilon.h": 0.6043336053026287, "position.epsilon.v": 0.8559801189242678, "position.k.h": 3.912237217720702, "position.k.v": 2.875855126389943, "position.observer.h": 0.7923945525010972, "position.observer.v": 0.3250775112928129, "velocity.c.h": 1.2712651608392016, "velocity.c.v": 3.3246900097839625, "velocity.epsilon.h": 0.35519143260918984, "velocity.epsilon.v": 0.6780274518518773, "velocity.k.h": 1.5805298167835862, "velocity.k.v": 0.6349297436165823, "velocity.observer.h": 0.2830088664544204, "velocity.observer.v": 3.558293259691019}
# base_gains: /work/main/feso_smc_controller_pkg/config/gains_track6r_eso_smc.yaml
# cost_weights: {"activity_weight": 0.2, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 8cc7bcd
# search_space_rule: per_axis_filter
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 2000
# trials_done: 400
# converged: True: best 3.89433 after 400 trials, 3.89433 after 267 (0.000 %)
# resumed: the 22 G study of tracklag9r (exported there at 184 trials) resumed 2026-12-25 from 06:24 UTC from a copy of its storage with the same definition (--trials 2000 --until-converged 0.01 --min-trials 400 --seed 0 --batch 4, --workers 1, nice 5-12; beside the stage-2 studies, load 2-5) to the stop rule
# shipped as gain set tracklag12r by `scripts/tune_study.py ship-cascade` from results/tune22g9/gains_eso_smc_realistic.yaml
attitude_controller:
  ros__parameters:
    controller_type: eso_smc
    gain_table: tracklag12r
    attitude:
      c: [4.416754, 4.416754, 4.416754]
      epsilon: [0.7017315, 0.7017315, 0.7017315]
      k: [10.9496, 10.9496, 10.9496]
      b0: [1.15, 0.32, 0.65]
      beta1: [135.7467, 135.7467, 135.7467]
      beta2: [434.3324, 614.2385, 614.2385]
      beta3: [1742.012, 2929.704, 2929.704]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [1.357467, 1.357467, 1.357467]
        delta_beta2_scale: [4.343324, 6.142385, 6.142385]
        delta_beta3_scale: [17.42012, 29.29704, 29.29704]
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
    gain_table: tracklag12r
    position:
      c: [1.516107, 1.516107, 0.8856932]
      epsilon: [0.01296908, 0.01296908, 0.002774473]
      k: [18.86623, 18.86623, 15.3203]
      b0: [2.41, 0.79, 0.92]
      beta1: [7.80649, 7.80649, 3.634178]
      beta2: [2.031376, 2.031376, 0.4402417]
      beta3: [0.5571905, 0.5571905, 0.05621533]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.0780649, 0.0780649, 0.03634178]
        delta_beta2_scale: [0.02031376, 0.02031376, 0.004402417]
        delta_beta3_scale: [0.005571905, 0.005571905, 0.0005621533]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [1.453552, 1.453552, 2.385141]
      epsilon: [0.01737441, 0.01737441, 0.007067595]
      k: [19.72572, 19.72572, 18.27351]
      b0: [7.21, 9.35, 1.27]
      beta1: [1.513227, 1.513227, 122.6439]
      beta2: [0.07632849, 0.07632849, 501.3843]
      beta3: [0.004058338, 0.004058338, 2160.601]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.01513227, 0.01513227, 1.226439]
        delta_beta2_scale: [0.0007632849, 0.0007632849, 5.013843]
        delta_beta3_scale: [4.058338e-05, 4.058338e-05, 21.60601]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.1186795, output_to_blade_pitch: 0.01169044}
