# Training set of issue 22 (part D): track_lag_realistic.yaml unchanged in its runs and its cost
# (the same six runs: the two helices and the hold at rotor lags 0.025, 0.05 and 0.1 s; the same
# per-axis space and position-weighted cost), started from gain set tracklag6rj instead of
# track6r: the tracklag6r studies' best points (their storages are gone, so each new study's
# trial 0 is that point), feso_smc_ro's with velocity.jerk_feed_forward on (the structural
# change of issue 22 D, docs/control.md "Jerk feed-forward"), smc's a copy of its tracklag6r file.
# Same rule for every type: the same runs, cost, sampler, seed, batch and stop rule.
# Run with the stop rule: scripts/tune.sh ... --until-converged 0.01 --min-trials 400.
name: track_lag_jerk_realistic
description: "track_lag_realistic from tracklag6rj (feso_smc_ro with the jerk feed-forward): track_realistic's helices and hold at rotor lags 0.025, 0.05 and 0.1 s; per-axis space, position-weighted cost"
base_gains: tracklag6rj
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
