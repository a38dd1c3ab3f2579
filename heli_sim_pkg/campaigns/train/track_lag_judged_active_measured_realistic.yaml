# Training set of issue 22 (part F): track_lag_judged_active_realistic.yaml (part G's, the same
# runs, cost, seed and stop rule) from the base gain set tracklag8rm: tracklag8r with the velocity
# loop's acceleration measured (velocity.acceleration_source: measured, docs/control.md
# "Acceleration source"). The studies of gain set tracklag10r. Part G's header follows.
# Training set of issue 22 (part G): track_lag_judged_realistic.yaml with command activity priced
# 4x higher (activity_weight 0.2 instead of 0.05), base gain set tracklag8r. Why: with the
# judged cost both tracklag8r studies spent activity freely (activity was 0.15 of feso_smc_ro's
# 1.50 and 0.18 of the SMC's 1.68); issue 22's target asks for the SMC's position at <= 0.6x its
# command activity, i.e. for a cost where activity matters. The same runs, sampler, seed, batch
# and stop rule (--until-converged 0.01 --min-trials 400) for every type.
name: track_lag_judged_active_measured_realistic
description: "track_lag_jerk_realistic's six trajectory runs priced by position and activity only, plus the attitude pulse test priced by attitude; activity priced 0.2; base tracklag8rm (the measured acceleration); per-axis space"
base_gains: tracklag8rm
seeds: [0]
search_space: per_axis_filter
scenarios:
  - {scenario: ../scenarios/train_helix_climb_ramp.yaml, weight: 1.0, cost: {attitude_rms_weight: 0.0, attitude_max_weight: 0.0}}
  - {scenario: ../scenarios/train_helix_descend_gust.yaml, weight: 1.0, cost: {attitude_rms_weight: 0.0, attitude_max_weight: 0.0}}
  - {scenario: ../scenarios/train_hover_payload_gust.yaml, weight: 1.0, cost: {attitude_rms_weight: 0.0, attitude_max_weight: 0.0}}
  - {scenario: ../scenarios/train_helix_climb_ramp.yaml, weight: 1.0, plant: {flapping_time_constant_s: 0.1}, cost: {attitude_rms_weight: 0.0, attitude_max_weight: 0.0}}
  - {scenario: ../scenarios/train_hover_payload_gust.yaml, weight: 1.0, plant: {flapping_time_constant_s: 0.1}, cost: {attitude_rms_weight: 0.0, attitude_max_weight: 0.0}}
  - {scenario: ../scenarios/train_helix_descend_gust.yaml, weight: 1.0, plant: {flapping_time_constant_s: 0.025}, cost: {attitude_rms_weight: 0.0, attitude_max_weight: 0.0}}
  - {scenario: tuned_attitude_gust, duration_s: 8.5, weight: 1.0}
cost: {position_max_weight: 20.0, position_rms_weight: 10.0, activity_weight: 0.2}
