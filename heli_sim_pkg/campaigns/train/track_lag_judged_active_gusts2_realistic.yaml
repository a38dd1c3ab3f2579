# Training set of issue 22 (ninth session): track_lag_judged_active_gusts_realistic.yaml (the same
# nine runs, cost, space, sampler, seed, batch and stop rule) from its result, gain set conv14r,
# for both types: feso_smc_ro's best ended with position.epsilon.v at 3.98 and smc's with
# position.k.v at 0.26, at the edges of the [1/4, 4] range, and a study whose best ends at a
# range edge is continued from its result (docs/campaigns.md, "Stop rule"). Both studies (200
# trials each, 2026-12-25 10:36-10:41 UTC) met the rule with their base as their best (smc
# 1.795, feso_smc_ro 1.409): the edges did not bind, nothing was shipped, conv14r stands.
name: track_lag_judged_active_gusts2_realistic
description: "track_lag_judged_active_gusts_realistic repeated from its result (conv14r, both types): feso_smc_ro's position.epsilon.v ended at 3.98 and smc's position.k.v at 0.26, range edges"
base_gains: conv14r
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
