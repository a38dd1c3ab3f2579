# Training set of issue 22 (part E): a cost that prices what the campaigns judge.
# track_lag_jerk_realistic.yaml's six trajectory runs (the two helices and the hold at rotor
# lags 0.025, 0.05 and 0.1 s), priced by position (max and RMS |error|, the fair comparisons'
# position families judge the largest max |position error|) and command activity only: their
# attitude terms (the inner loop's error against the outer loops' own tilt commands, which no
# family judges) are 0. Attitude is priced where the campaigns judge it, in an attitude-mode
# disturbance run (the paper's 10 N·m pulse on all axes, tuned_attitude_gust, cut 0.5 s after its
# window: not the wind_gust family's 1-cos gust, which stays unseen). Why: with the old cost the
# attitude terms were 2.0-2.2 of a 3.4-3.7 trial cost on the trajectory runs, where feso_smc_ro
# already had the lower attitude error and the larger position error (docs/results.md, "A cost
# that prices what is judged"). Base gain set tracklag7r. Same rule for every type: the same
# runs, cost, sampler, seed, batch and stop rule (--until-converged 0.01 --min-trials 400).
name: track_lag_judged_realistic
description: "track_lag_jerk_realistic's six trajectory runs priced by position and activity only, plus the attitude pulse test priced by attitude; base tracklag7r; per-axis space"
base_gains: tracklag7r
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
cost: {position_max_weight: 20.0, position_rms_weight: 10.0, activity_weight: 0.05}
