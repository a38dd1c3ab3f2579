# Training set of issue 22 (ninth session): track_lag_judged_active_realistic.yaml's seven runs,
# cost (activity priced 0.2), per-axis space, sampler, seed, batch and stop rule, unchanged. What
# changed is the aircraft it is flown on: since the eighth session the realistic profile starts
# the estimator's gyro-bias estimate converged (estimator.initial_gyro_bias: converged,
# docs/sensors.md "The estimator's start"); every earlier realistic study was flown with the
# bias loop's 4 s start transient in each run, a disturbance a mission does not start with. The
# smc and feso_smc_ro studies are run again from tracklag12r (each type's newest full-cascade
# set; smc's = tracklag11r's) on the profile as it is now: gain set conv13r (the studies' best)
# and the front points front13r_a<L> (docs/results.md sec. 8, "The estimator's floor").
name: track_lag_judged_active_conv_realistic
description: "track_lag_judged_active_realistic's runs, cost, per-axis space and stop rule, flown on the realistic profile with the estimator's converged gyro-bias start (eighth session); base tracklag12r for both types"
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
  - {scenario: tuned_attitude_gust, duration_s: 8.5, weight: 1.0}
cost: {position_max_weight: 20.0, position_rms_weight: 10.0, activity_weight: 0.2}
