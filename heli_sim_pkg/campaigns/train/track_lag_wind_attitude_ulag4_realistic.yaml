# Training set of issue 22 (seventh session): track_lag_wind_attitude_ulag_realistic.yaml (the
# same runs, windows, weights, rule, stage and stop rule) from the results of its second
# repetition track_lag_wind_attitude_ulag3_realistic.yaml, gain set wind12rx, for both types (the
# third repetition: feso_smc_ro's fuzzy multiplier ended at 0.253, the range's lower edge, and
# the repetition improved its best by 1.1 %). The second repetition's text follows.
# Why: the feso_smc_ro study of that set ended with its observer multiplier at
# 3.56 and the best trials at 3.8-4.0, the edge of the [1/4, 4] range (the study measured the
# range, not the law): the stage is repeated from its result, for both types, as a study whose
# best ends at a range edge is continued (docs/campaigns.md, "Stop rule").
name: track_lag_wind_attitude_ulag4_realistic
description: "Stage 2 of the cascade repeated a third time (from wind12rx, both types): the attitude loop alone, on the judged runs plus attitude hold through wind steps at three rotor lags"
base_gains: wind12rx
seeds: [0]
search_space: per_axis_filter
loops: [attitude]
scenarios:
  - {scenario: ../scenarios/train_helix_climb_ramp.yaml, weight: 1.0, cost: {attitude_rms_weight: 0.0, attitude_max_weight: 0.0}}
  - {scenario: ../scenarios/train_helix_descend_gust.yaml, weight: 1.0, cost: {attitude_rms_weight: 0.0, attitude_max_weight: 0.0}}
  - {scenario: ../scenarios/train_hover_payload_gust.yaml, weight: 1.0, cost: {attitude_rms_weight: 0.0, attitude_max_weight: 0.0}}
  - {scenario: ../scenarios/train_helix_climb_ramp.yaml, weight: 1.0, plant: {flapping_time_constant_s: 0.1}, cost: {attitude_rms_weight: 0.0, attitude_max_weight: 0.0}}
  - {scenario: ../scenarios/train_hover_payload_gust.yaml, weight: 1.0, plant: {flapping_time_constant_s: 0.1}, cost: {attitude_rms_weight: 0.0, attitude_max_weight: 0.0}}
  - {scenario: ../scenarios/train_helix_descend_gust.yaml, weight: 1.0, plant: {flapping_time_constant_s: 0.025}, cost: {attitude_rms_weight: 0.0, attitude_max_weight: 0.0}}
  - {scenario: tuned_attitude_gust, duration_s: 8.5, weight: 1.0, window: disturbance}
  - {scenario: ../scenarios/train_attitude_wind_steps.yaml, weight: 1.0, window: disturbance, cost: {attitude_max_weight: 1.0}}
  - {scenario: ../scenarios/train_attitude_wind_steps.yaml, weight: 1.0, window: disturbance, plant: {flapping_time_constant_s: 0.1}, cost: {attitude_max_weight: 1.0}}
  - {scenario: ../scenarios/train_attitude_wind_steps.yaml, weight: 1.0, window: disturbance, plant: {flapping_time_constant_s: 0.025}, cost: {attitude_max_weight: 1.0}}
cost: {position_max_weight: 20.0, position_rms_weight: 10.0, activity_weight: 0.2}
