# Training set of issue 22 (part C) for the whole cascade on the realistic profile: the tracking
# set track_realistic.yaml flown at three rotor (flapping) lags instead of the profile's one.
# Why: gains tuned at 0.05 s only made feso_smc_ro 6.6x the SMC's error with a slow rotor
# (0.08-0.12 s, docs/results.md sec. 8); an aircraft's rotor lag is known only to a factor of
# about two before identification, so the gains must hold across it. The same three scenarios
# (two helices with a payload ramp / a gust and downdraft, a hold through payload steps and an
# updraft) at the profile's 0.05 s, the climbing helix and the hold again with a slow rotor
# (0.1 s), the descending helix with a fast one (0.025 s): lags 0.025-0.1 s, a factor of two
# either side of the profile's. Still none of them a fair-comparison family (a test checks it);
# the unseen slow-rotor family (0.08-0.12 s) is now unseen in its path, heights and
# disturbances, not in its rotor lag. Same cost and per-axis space as track_realistic.
# Run with the stop rule: scripts/tune.sh ... --until-converged 0.01.
name: track_lag_realistic
description: "Cascade on the realistic aircraft: track_realistic's helices and hold at rotor lags 0.025, 0.05 and 0.1 s; per-axis space, position-weighted cost"
base_gains: track6r
seeds: [0]
search_space: per_axis
scenarios:
  - {scenario: ../scenarios/train_helix_climb_ramp.yaml, weight: 1.0}
  - {scenario: ../scenarios/train_helix_descend_gust.yaml, weight: 1.0}
  - {scenario: ../scenarios/train_hover_payload_gust.yaml, weight: 1.0}
  - {scenario: ../scenarios/train_helix_climb_ramp.yaml, weight: 1.0, plant: {flapping_time_constant_s: 0.1}}
  - {scenario: ../scenarios/train_hover_payload_gust.yaml, weight: 1.0, plant: {flapping_time_constant_s: 0.1}}
  - {scenario: ../scenarios/train_helix_descend_gust.yaml, weight: 1.0, plant: {flapping_time_constant_s: 0.025}}
cost: {position_max_weight: 20.0, position_rms_weight: 10.0, activity_weight: 0.05}
