# Training set of issue 22 (seventh session): the cascade's second stage, the attitude loop
# re-tuned with the outer loops held. Why: the fair comparisons judge attitude through a 1-cos
# wind gust, and the one attitude run of track_lag_judged_active_realistic (a body-moment pulse)
# does not judge attitude as that family does: among feso_smc_ro's trials at <= 0.6x the SMC's
# activity its attitude terms span only 0.60-0.69, so no point of the converged studies could be
# chosen for the gusts. A wind acts through the rotor's flapping and the fuselage drag; three
# attitude-hold runs through sharp-edged wind steps on several axes (train_attitude_wind_steps,
# steps, not the judged 1-cos shape) at the three rotor lags the set already flies are added.
# The six trajectory runs and the pulse stay, priced as before, so the attitude loop is judged
# on the position and the activity it gives the whole cascade too. The attitude runs' cost
# reads their disturbance window only (`window: disturbance`, as the gust family's headline
# does): the mean over every window, the earlier sets' rule, also read the `evaluation`
# window, the whole run, whose largest error is the commanded 5-deg step at t = 0 (5.0 deg for
# every gain set), and whose RMS prices the step response no family judges. The wind runs'
# max is weighted 1.0 per deg (the set's 0.5): the gust family's headline is the max.
# Only the attitude loop is searched (`loops: [attitude]`); each type starts from the point of
# its converged study that issue 22's verdict compares: smc its best (tracklag11r), feso_smc_ro
# its front point at 0.52x the SMC's training activity (front9rl_a052). The same sampler, seed,
# batch and stop rule for both types.
name: track_lag_wind_attitude_realistic
description: "Stage 2 of the cascade: the attitude loop alone, on track_lag_judged_active_realistic's runs plus attitude hold through wind steps at three rotor lags; base smc tracklag11r, feso_smc_ro front9rl_a052"
base_gains: {smc: tracklag11r, feso_smc_ro: front9rl_a052}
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
