# Training set of issue 22 (seventh session): track_lag_wind_attitude_realistic.yaml (the same
# runs, windows, weights, search rule, stage and stop rule) with feso_smc_ro's base the
# front9rl_a052 point with the attitude loop's input-lag model on (front9rl_a052u:
# attitude.input_lag_s = 0.068, 0.068, 0.013 s, the nominal chain's lags; searched as one
# multiplier, `attitude.input_lag`). Why: in the first stage-2 study both laws' attitude loops
# ended at their stability margin on the realistic aircraft (x1.5 on c and k, or x2 on the
# observer's bandwidth, made the gust runs oscillate at 6-10 deg): the reduced ESO read the
# 0.07 s between its output and the moment as disturbance and fed it back, the velocity loop's
# problem of issue 22 D (docs/control.md, "Input-lag model"). The SMC has no observer to give
# the model: its base, runs and result are those of the first stage-2 set.
name: track_lag_wind_attitude_ulag_realistic
description: "Stage 2 of the cascade: the attitude loop alone, on track_lag_judged_active_realistic's runs plus attitude hold through wind steps at three rotor lags; base smc tracklag11r, feso_smc_ro front9rl_a052u (the input-lag model on)"
base_gains: {smc: tracklag11r, feso_smc_ro: front9rl_a052u}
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
