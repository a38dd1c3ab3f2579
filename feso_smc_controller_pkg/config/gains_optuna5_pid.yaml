# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: pid-ideal-attitude-s0
# storage: sqlite:////work/wt25/results/tune25/gains_attitude_pid_ideal.optuna.db
# trial: 19
# cost: 1.5268388875871226
# cost_terms: {"activity": 0.0011885537508702717, "att_max": 1.3335216795874203, "att_rms": 0.1921286542488323, "divergence": 0.0, "limit": 0.0, "pos_max": 0.0, "pos_rms": 0.0}
# raw_terms: {"activity": 0.11885537508702716, "activity_available": true, "att_max": 2.6670433591748406, "att_rms": 0.1921286542488323, "diverged_runs": 0, "limit": 0.0029985007496251873, "pos_max": 0.0, "pos_rms": 0.0}
# controller: pid
# profile: ideal
# training_set: heli_sim_pkg/campaigns/train/attitude.yaml (sha1 cf65aa72b59b)
# training_runs: ["tuned_attitude_gust/s0", "tuned_attitude_payload/s0"]
# trials: 30
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.angle_p": [0.25, 4.0], "attitude.rate_i": [0.25, 4.0], "attitude.rate_p": [0.25, 4.0]}
# multipliers: {"attitude.angle_p": 3.9319926480280407, "attitude.rate_i": 0.6908809122273961, "attitude.rate_p": 3.7028918069547045}
# base_gains: /work/wt25/feso_smc_controller_pkg/config/gains_hand_pid.yaml
# cost_weights: {"activity_weight": 0.01, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 0.5, "position_rms_weight": 1.0}
# git_commit: 38c9af1
attitude_controller:
  ros__parameters:
    controller_type: pid
    gain_table: tuned_pid_ideal
    attitude:
      angle_p: [19.65996, 19.65996, 19.65996]
      rate_max: [2.0, 2.0, 2.0]
      rate_p: [0.2147677, 0.2888256, 0.5109991]
      rate_i: [0.2003555, 0.2694436, 0.4767078]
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
      pos_p: [0.5, 0.5, 1.0]
      vel_ff: [1.0, 1.0, 1.0]
    velocity:
      vel_p: [1.0, 1.0, 2.0]
      vel_i: [0.3, 0.3, 0.5]
      vel_d: [0.0, 0.0, 0.0]
      vel_imax: [2.0, 2.0, 4.0]
      filt_e_hz: [0.0, 0.0, 0.0]
      filt_d_hz: [5.0, 5.0, 5.0]
      accel_ff: [1.0, 1.0, 1.0]
    collective: {trim_rad: 0.1186795, per_accel: 0.0092}
# shipped as gain set optuna5 (issue 25) from results/tune25/gains_attitude_pid_ideal.yaml: the ideal profile's recipe of optuna5/optuna6 (30 trials of train/attitude.yaml from gains_hand_pid.yaml, then 30 of train/cascade.yaml from that study's file)
