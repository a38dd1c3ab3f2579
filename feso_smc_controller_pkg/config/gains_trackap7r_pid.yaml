# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: pid-realistic_ap-track_realistic_ap-s0
# storage: sqlite:///results/tune26e/gains_pid_realistic_ap.optuna.db
# trial: 430
# cost: 9.603162769422408
# cost_terms: {"activity": 0.027672133185209315, "att_max": 2.826813117226145, "att_rms": 1.1213748875638239, "divergence": 0.0, "limit": 0.0, "pos_max": 4.952635292492099, "pos_rms": 0.6746673389551295}
# raw_terms: {"activity": 0.5534426637041862, "activity_available": true, "att_max": 5.65362623445229, "att_rms": 1.1213748875638239, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.24763176462460493, "pos_rms": 0.06746673389551296}
# controller: pid
# profile: realistic_ap
# training_set: heli_sim_pkg/campaigns/train/track_realistic_ap.yaml (sha1 3956e950555f)
# training_runs: ["train_helix_climb_ramp_ap/s0", "train_helix_descend_gust_ap/s0", "train_hover_payload_gust_ap/s0"]
# trials: 800
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.angle_p": [0.25, 4.0], "attitude.rate_i": [0.25, 4.0], "attitude.rate_p": [0.25, 4.0], "position.pos_p.h": [0.25, 4.0], "position.pos_p.v": [0.25, 4.0], "velocity.vel_i.h": [0.25, 4.0], "velocity.vel_i.v": [0.25, 4.0], "velocity.vel_p.h": [0.25, 4.0], "velocity.vel_p.v": [0.25, 4.0]}
# multipliers: {"attitude.angle_p": 3.312264047240157, "attitude.rate_i": 1.1510173985158345, "attitude.rate_p": 0.895862372564479, "position.pos_p.h": 0.5167311284081346, "position.pos_p.v": 0.7115348389456345, "velocity.vel_i.h": 1.6559117125900158, "velocity.vel_i.v": 0.2614269787677279, "velocity.vel_p.h": 0.902407650104883, "velocity.vel_p.v": 2.203404659855627}
# base_gains: /work/main/feso_smc_controller_pkg/config/gains_track6rap_pid.yaml
# cost_weights: {"activity_weight": 0.05, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 655efea-dirty
# search_space_rule: per_axis
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 400, at most 800
# trials_done: 540
# converged: True: best 9.60316 after 540 trials, 9.63597 after 360 (0.340 %)
# picked by `scripts/tune_study.py pick` (the lowest training cost on heli_sim_pkg/campaigns/train/track_realistic_ap.yaml, profile realistic_ap, of: results/tune26e/gains_pid_realistic_ap.yaml: 9.60316; feso_smc_controller_pkg/config/gains_trackap6r_pid.yaml: 10.2521): results/tune26e/gains_pid_realistic_ap.yaml
# shipped as gain set trackap7r by `scripts/tune_study.py ship-cascade` from results/tune26e/pick/gains_pid.yaml
attitude_controller:
  ros__parameters:
    controller_type: pid
    gain_table: trackap7r
    attitude:
      angle_p: [24.84997, 24.84997, 24.84997]
      rate_max: [2.0, 2.0, 2.0]
      rate_p: [0.004156872, 0.02400659, 0.08987291]
      rate_i: [0.03871352, 0.2235767, 0.8369987]
      rate_d: [0.0, 0.0, 0.0]
      rate_ff: [0.0, 0.0, 0.0]
      rate_imax: [0.005811327043622873, 0.024955859656462437, 0.1056127523922932]
      i_leak_min: [0.0, 0.0, 0.0]
      i_leak_per_s: [0.0, 0.0, 0.0]
      filt_t_hz: [0.0, 0.0, 0.0]
      filt_e_hz: [0.0, 0.0, 0.0]
      filt_d_hz: [20.0, 20.0, 20.0]
      trim_rad: [0.0008428725451569419, 0.0, 0.13927507344198878]
position_controller:
  ros__parameters:
    controller_type: pid
    gain_table: trackap7r
    position:
      pos_p: [0.4768804, 0.4768804, 2.757134]
      vel_ff: [1.0, 1.0, 1.0]
    velocity:
      vel_p: [3.588187, 3.588187, 17.20132]
      vel_i: [1.894401, 1.894401, 0.1358637]
      vel_d: [0.0, 0.0, 0.0]
      vel_imax: [2.0, 2.0, 4.0]
      filt_e_hz: [0.0, 0.0, 0.0]
      filt_d_hz: [5.0, 5.0, 5.0]
      accel_ff: [1.0, 1.0, 1.0]
    collective: {trim_rad: 0.09645602475988953, per_accel: 0.007269111506073698}
