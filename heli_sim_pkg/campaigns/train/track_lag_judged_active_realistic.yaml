# Training set of issue 22 (part G): track_lag_judged_realistic.yaml with command activity priced
# 4x higher (activity_weight 0.2 instead of 0.05), base gain set tracklag8r. Why: with the
# judged cost both tracklag8r studies spent activity freely (activity was 0.15 of feso_smc_ro's
# 1.50 and 0.18 of the SMC's 1.68); issue 22's target asks for the SMC's position at <= 0.6x its
# command activity, i.e. for a cost where activity matters. The same runs, sampler, seed, batch
# and stop rule (--until-converged 0.01 --min-trials 400) for every type.
# Each type starts from its own newest gain file (base_gains, a mapping since issue 22 G:
# smc and feso_smc_ro tracklag8r (the default); the types tracklag8r has no file of their
# newest sets: feso_smc_gyro, smc_bl and pid tracklag6r, eso_smc and feso_smc track6r). The smc and feso_smc_ro
# studies read this file before it named a base per type (commit 4435e36, sha1 in their
# headers: base_gains: tracklag8r, the same base, runs and cost).
name: track_lag_judged_active_realistic
description: "track_lag_jerk_realistic's six trajectory runs priced by position and activity only, plus the attitude pulse test priced by attitude; activity priced 0.2; base each type's newest set (tracklag8r, tracklag6r, track6r); per-axis space"
base_gains: {default: tracklag8r, feso_smc_gyro: tracklag6r, smc_bl: tracklag6r, pid: tracklag6r, eso_smc: track6r, feso_smc: track6r}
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
