# Training set of issue 22 (ninth session): track_lag_judged_active_conv_realistic.yaml (the same
# seven runs, cost, per-axis space, base tracklag12r, sampler, seed, batch and stop rule, on the
# realistic profile with the estimator's converged start) plus a position hold through a train
# of 1-cos gusts, mostly vertical (scenarios/train_hover_gust_train.yaml, its header says why),
# at the nominal and the slow rotor lag, priced like the other trajectory runs. Gain set conv14r
# (smc and feso_smc_ro; docs/results.md sec. 8, "The estimator's floor").
name: track_lag_judged_active_gusts_realistic
description: "track_lag_judged_active_conv_realistic plus a position hold through a train of vertical and mixed 1-cos gusts at two rotor lags (priced by position and activity); base tracklag12r; converged estimator start"
base_gains: tracklag12r
seeds: [0]
search_space: per_axis_filter
scenarios:
  - {scenario: ../scenarios/train_helix_climb_ramp.yaml, weight: 1.0, cost: {attitude_rms_weight: 0.0, attitude_max_weight: 0.0}}
  - {scenario: ../scenarios/train_helix_descend_gust.yaml, weight: 1.0, cost: {attitude_rms_weight: 0.0, attitude_max_weight: 0.0}}
  - {scenario: ../scenarios/train_hover_payload_gust.yaml, weight: 1.0, cost: {attitude_rms_weight: 0.0, attitude_max_weight: 0.0}}
  - {scenario: ../scenarios/train_helix_climb_ramp.yaml, weight: 1.0, plant: {flapping_time_constant_s: 0.1}, cost: {attitude_rms_weight: 0.0, attitude_max_weight: 0.0}}
  - {scenario: ../scenarios/train_hover_payload_gust.yaml, weight: 1.0, plant: {flapping_time_constant_s: 0.1}, cost: {attitude_rms_weight: 0.0, attitude_max_weight: 0.0}}
  - {scenario: ../scenarios/train_helix_descend_gust.yaml, weight: 1.0, plant: {flapping_time_constant_s: 0.025}, cost: {attitude_rms_weight: 0.0, attitude_max_weight: 0.0}}
  - {scenario: ../scenarios/train_hover_gust_train.yaml, weight: 1.0, cost: {attitude_rms_weight: 0.0, attitude_max_weight: 0.0}}
  - {scenario: ../scenarios/train_hover_gust_train.yaml, weight: 1.0, plant: {flapping_time_constant_s: 0.1}, cost: {attitude_rms_weight: 0.0, attitude_max_weight: 0.0}}
  - {scenario: tuned_attitude_gust, duration_s: 8.5, weight: 1.0}
cost: {position_max_weight: 20.0, position_rms_weight: 10.0, activity_weight: 0.2}
