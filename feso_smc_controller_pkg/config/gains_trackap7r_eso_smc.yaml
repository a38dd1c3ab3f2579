# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: eso_smc-realistic_ap-track_realistic_ap-s0
# storage: sqlite:////work/wt26c/results/tune26c/gains_eso_smc_realistic_ap.optuna.db
# trial: 748
# cost: 7.939219603811076
# cost_terms: {"activity": 0.6452144123962485, "att_max": 2.2832607691098246, "att_rms": 1.0723614585669288, "divergence": 0.0, "limit": 0.0, "pos_max": 3.383611792855807, "pos_rms": 0.5547711708822669}
# raw_terms: {"activity": 12.904288247924969, "activity_available": true, "att_max": 4.566521538219649, "att_rms": 1.0723614585669288, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.16918058964279034, "pos_rms": 0.055477117088226696}
# controller: eso_smc
# profile: realistic_ap
# training_set: heli_sim_pkg/campaigns/train/track_realistic_ap.yaml (sha1 3956e950555f)
# training_runs: ["train_helix_climb_ramp_ap/s0", "train_helix_descend_gust_ap/s0", "train_hover_payload_gust_ap/s0"]
# trials: 800
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.c": [0.25, 4.0], "attitude.epsilon": [0.25, 4.0], "attitude.k": [0.25, 4.0], "attitude.observer": [0.25, 4.0], "position.c.h": [0.25, 4.0], "position.c.v": [0.25, 4.0], "position.epsilon.h": [0.25, 4.0], "position.epsilon.v": [0.25, 4.0], "position.k.h": [0.25, 4.0], "position.k.v": [0.25, 4.0], "position.observer.h": [0.25, 4.0], "position.observer.v": [0.25, 4.0], "velocity.c.h": [0.25, 4.0], "velocity.c.v": [0.25, 4.0], "velocity.epsilon.h": [0.25, 4.0], "velocity.epsilon.v": [0.25, 4.0], "velocity.k.h": [0.25, 4.0], "velocity.k.v": [0.25, 4.0], "velocity.observer.h": [0.25, 4.0], "velocity.observer.v": [0.25, 4.0]}
# multipliers: {"attitude.c": 0.2602878000748516, "attitude.epsilon": 2.6695210323001985, "attitude.k": 0.8908034047599339, "attitude.observer": 2.092538221181803, "position.c.h": 0.8514154186693108, "position.c.v": 3.243315286690601, "position.epsilon.h": 0.9528118425879009, "position.epsilon.v": 1.3787689733620692, "position.k.h": 0.2768664999820851, "position.k.v": 1.1841067920493082, "position.observer.h": 1.6062462763630492, "position.observer.v": 3.242859192133583, "velocity.c.h": 0.6610288008546321, "velocity.c.v": 1.0929371976946178, "velocity.epsilon.h": 0.26604875746341305, "velocity.epsilon.v": 0.29106583077003106, "velocity.k.h": 3.4057815622201657, "velocity.k.v": 1.3682233774099672, "velocity.observer.h": 0.26143965125701163, "velocity.observer.v": 1.2093413589998707}
# base_gains: /work/wt26c/feso_smc_controller_pkg/config/gains_track6rap_eso_smc.yaml
# cost_weights: {"activity_weight": 0.05, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: f623e65
# search_space_rule: per_axis
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 800
# trials_done: 800
# converged: False: best 7.93922 after 800 trials, 8.68888 after 534 (8.628 %)
# shipped as gain set trackap6r by `scripts/tune_study.py ship-cascade` from results/tune26c/gains_eso_smc_realistic_ap.yaml
# picked by `scripts/tune_study.py pick` (the lowest training cost on heli_sim_pkg/campaigns/train/track_realistic_ap.yaml, profile realistic_ap, of: results/tune26e/gains_eso_smc_realistic_ap.yaml: 8.01861; feso_smc_controller_pkg/config/gains_trackap6r_eso_smc.yaml: 8.00968): feso_smc_controller_pkg/config/gains_trackap6r_eso_smc.yaml
# shipped as gain set trackap7r by `scripts/tune_study.py ship-cascade` from results/tune26e/pick/gains_eso_smc.yaml
attitude_controller:
  ros__parameters:
    controller_type: eso_smc
    gain_table: trackap7r
    attitude:
      c: [0.6726193, 0.6726193, 0.6726193]
      epsilon: [6.399109, 6.399109, 6.399109]
      k: [5.397582, 5.397582, 5.397582]
      b0: [1.15, 0.32, 0.65]
      beta1: [200.7645, 200.7645, 200.7645]
      beta2: [950.0304, 1343.545, 1343.545]
      beta3: [5635.391, 9477.56, 9477.56]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [2.007645, 2.007645, 2.007645]
        delta_beta2_scale: [9.500304, 13.43545, 13.43545]
        delta_beta3_scale: [56.35391, 94.7756, 94.7756]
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
    controller_type: eso_smc
    gain_table: trackap7r
    position:
      c: [0.3328283, 0.3328283, 2.801608]
      epsilon: [0.02044748, 0.02044748, 0.004468979]
      k: [1.335151, 1.335151, 6.307991]
      b0: [2.41, 0.79, 0.92]
      beta1: [15.82437, 15.82437, 36.25328]
      beta2: [8.347025, 8.347025, 43.81002]
      beta3: [4.641044, 4.641044, 55.80566]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.1582437, 0.1582437, 0.3625328]
        delta_beta2_scale: [0.08347025, 0.08347025, 0.4381002]
        delta_beta3_scale: [0.04641044, 0.04641044, 0.5580566]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [0.7558137, 0.7558137, 0.784076]
      epsilon: [0.01301394, 0.01301394, 0.003034]
      k: [42.50569, 42.50569, 39.37798]
      b0: [7.21, 9.35, 1.27]
      beta1: [1.397898, 1.397898, 41.68245]
      beta2: [0.06513726, 0.06513726, 57.91421]
      beta3: [0.003199355, 0.003199355, 84.81956]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.01397898, 0.01397898, 0.4168245]
        delta_beta2_scale: [0.0006513726, 0.0006513726, 0.5791421]
        delta_beta3_scale: [3.199355e-05, 3.199355e-05, 0.8481956]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.09645602475988953, output_to_blade_pitch: 0.009236861382093987}
