# Tuned gains written by scripts/tune.sh (heli_sim_pkg.campaign.tuning): NOT the paper's gains.
# One optimizer, one budget and one search-space rule for every controller type (docs/campaigns.md).
# study: pid-realistic-track_realistic-s0
# storage: sqlite:////work/wt25/results/tune25/gains_pid_realistic.optuna.db
# trial: 272
# cost: 5.313160032539068
# cost_terms: {"activity": 0.010979160613424544, "att_max": 1.5305249789697366, "att_rms": 0.5929006140879979, "divergence": 0.0, "limit": 0.0, "pos_max": 2.6795134430918655, "pos_rms": 0.499241835776044}
# raw_terms: {"activity": 0.21958321226849087, "activity_available": true, "att_max": 3.061049957939473, "att_rms": 0.5929006140879979, "diverged_runs": 0, "limit": 0.0, "pos_max": 0.13397567215459327, "pos_rms": 0.04992418357760439}
# controller: pid
# profile: realistic
# training_set: heli_sim_pkg/campaigns/train/track_realistic.yaml (sha1 e96730da277d)
# training_runs: ["train_helix_climb_ramp/s0", "train_helix_descend_gust/s0", "train_hover_payload_gust/s0"]
# trials: 292
# batch: 4
# sampler: optuna TPESampler(multivariate, constant_liar), seed 0
# search_space: {"attitude.angle_p": [0.25, 4.0], "attitude.rate_i": [0.25, 4.0], "attitude.rate_p": [0.25, 4.0], "position.pos_p.h": [0.25, 4.0], "position.pos_p.v": [0.25, 4.0], "velocity.vel_i.h": [0.25, 4.0], "velocity.vel_i.v": [0.25, 4.0], "velocity.vel_p.h": [0.25, 4.0], "velocity.vel_p.v": [0.25, 4.0]}
# multipliers: {"attitude.angle_p": 1.5004822887633724, "attitude.rate_i": 0.99787800620991, "attitude.rate_p": 0.688322651312696, "position.pos_p.h": 1.8457583234071318, "position.pos_p.v": 3.874910683557871, "velocity.vel_i.h": 3.813410740870856, "velocity.vel_i.v": 1.0394005306495868, "velocity.vel_p.h": 3.9762374319533853, "velocity.vel_p.v": 3.9033503785939474}
# base_gains: /work/wt25/feso_smc_controller_pkg/config/gains_hand_pid.yaml
# cost_weights: {"activity_weight": 0.05, "attitude_max_weight": 0.5, "attitude_rms_weight": 1.0, "divergence_penalty": 1000.0, "limit_allowance": 0.01, "limit_penalty": 100.0, "position_max_weight": 20.0, "position_rms_weight": 10.0}
# git_commit: 92b2a9c
# search_space_rule: per_axis
# stop_rule: best cost improved by < 1 % over the last third of the trials, after >= 120, at most 292
# trials_done: 296
# converged: False: best 5.31316 after 296 trials, 5.61912 after 198 (5.445 %)
attitude_controller:
  ros__parameters:
    controller_type: pid
    gain_table: tuned_pid_realistic
    attitude:
      angle_p: [7.502411, 7.502411, 7.502411]
      rate_max: [2.0, 2.0, 2.0]
      rate_p: [0.03992271, 0.05368917, 0.09498853]
      rate_i: [0.2893846, 0.3891724, 0.6885358]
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
    gain_table: tuned_pid_realistic
    position:
      pos_p: [0.9228792, 0.9228792, 3.874911]
      vel_ff: [1.0, 1.0, 1.0]
    velocity:
      vel_p: [3.976237, 3.976237, 7.806701]
      vel_i: [1.144023, 1.144023, 0.5197003]
      vel_d: [0.0, 0.0, 0.0]
      vel_imax: [2.0, 2.0, 4.0]
      filt_e_hz: [0.0, 0.0, 0.0]
      filt_d_hz: [5.0, 5.0, 5.0]
      accel_ff: [1.0, 1.0, 1.0]
    collective: {trim_rad: 0.1186795, per_accel: 0.0092}
# shipped as gain set track6r (issue 25) from results/tune25/gains_pid_realistic.yaml: issue 22's recipe (train/track_realistic.yaml, per-axis, seed 0, batch 4, stop rule 1 % after >= 120, at most 800) from gains_hand_pid.yaml, STOPPED at 296 trials for the session's time (the rule not met: 5.4 % better than after trial 198); four multipliers at the range's top (4): the hand set's outer loops were too soft
