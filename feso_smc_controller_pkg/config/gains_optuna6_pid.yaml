# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: pid-ideal-cascade-s0
# storage: sqlite:////work/wt25/results/tune25/gains_pid_ideal.optuna.db
# trial: 14
# cost: 19.683276798334063
# cost_terms: {"activity": 0.020617498816828114, "att_max": 13.699986137527413, "att_rms": 3.2459126452203027, "divergence": 0.0, "limit": 0.0, "pos_max": 1.9387260760089453, "pos_rms": 0.7780344407605749}
# raw_terms: {"activity": 2.0617498816828115, "activity_available": true, "att_max": 27.399972275054825, "att_rms": 3.2459126452203027, "diverged_runs": 0, "limit": 0.008747266479225243, "pos_max": 3.8774521520178906, "pos_rms": 0.7780344407605749}
# controller: pid
# profile: ideal
# training_set: results/tune25/cascade_pid_ideal.yaml (sha1 4b78e6a82410)
# training_runs: ["train_position_steps/s0"]
# trials: 30
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.angle_p": [0.25, 4.0], "attitude.rate_i": [0.25, 4.0], "attitude.rate_p": [0.25, 4.0], "position.pos_p": [0.25, 4.0], "velocity.vel_i": [0.25, 4.0], "velocity.vel_p": [0.25, 4.0]}
# multipliers: {"attitude.angle_p": 0.40293777267355474, "attitude.rate_i": 0.3895377424647842, "attitude.rate_p": 1.271274925219795, "position.pos_p": 2.8079533075982197, "velocity.vel_i": 0.5565304121660151, "velocity.vel_p": 2.589069557721865}
# base_gains: /work/wt25/results/tune25/gains_attitude_pid_ideal.yaml
# cost_weights: {"activity_weight": 0.01, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 0.5, "position_rms_weight": 1.0}
# git_commit: 38c9af1
attitude_controller:
  ros__parameters:
    controller_type: pid
    gain_table: tuned_pid_ideal
    attitude:
      angle_p: [7.92174, 7.92174, 7.92174]
      rate_max: [2.0, 2.0, 2.0]
      rate_p: [0.2730288, 0.3671767, 0.6496203]
      rate_i: [0.07804603, 0.1049585, 0.1856957]
      rate_d: [0.0, 0.0, 0.0]
      rate_ff: [0.0, 0.0, 0.0]
      rate_imax: [0.05, 0.05, 0.1]
      i_leak_min: [0.0, 0.0, 0.0]
      i_leak_per_s: [0.0, 0.0, 0.0]
      filt_t_hz: [0.0, 0.0, 0.0]
      filt_e_hz: [0.0, 0.0, 0.0]
      filt_d_hz: [20.0, 20.0, 20.0]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: pid
    gain_table: tuned_pid_ideal
    position:
      pos_p: [1.403977, 1.403977, 2.807953]
      vel_ff: [1.0, 1.0, 1.0]
    velocity:
      vel_p: [2.58907, 2.58907, 5.178139]
      vel_i: [0.1669591, 0.1669591, 0.2782652]
      vel_d: [0.0, 0.0, 0.0]
      vel_imax: [2.0, 2.0, 4.0]
      filt_e_hz: [0.0, 0.0, 0.0]
      filt_d_hz: [5.0, 5.0, 5.0]
      accel_ff: [1.0, 1.0, 1.0]
    collective: {trim_rad: 0.1186795, per_accel: 0.0092}
# shipped as gain set optuna6 (issue 25) from results/tune25/gains_pid_ideal.yaml: the ideal profile's recipe of optuna5/optuna6 (30 trials of train/attitude.yaml from gains_hand_pid.yaml, then 30 of train/cascade.yaml from that study's file)
