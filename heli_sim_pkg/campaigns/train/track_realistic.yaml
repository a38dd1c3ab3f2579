# Training set of issue 22 for the whole cascade on the realistic profile: what the fair
# comparisons judge (tracking curved paths, vertical disturbance rejection), on scenarios none of
# them is a family of (a test checks it): two helices at 3.1 and 3.9 m/s climbing 1 m/s and
# descending 0.5 m/s with a vertical wave, under a payload ramp and a 1-cos gust with a
# downdraft; a hold through payload steps and an updraft. No position steps: their error is
# mostly the lag behind a 5-m jump (SMC 3.4 m max), which nothing judges and which would
# outweigh the tracking. Cost: the fair comparisons judge the largest position max |error|, so
# position counts 20 per m of max and 10 per m of RMS (5 cm of max = 1 deg of attitude RMS; the
# SMC's helix errors are 3-9 cm), and activity 0.05 per rad/s (judged against the SMC's).
# Per-axis search space (horizontal vs vertical multipliers in the position and velocity
# loops). Run with the stop rule: scripts/tune.sh ... --until-converged 0.01.
name: track_realistic
description: "Cascade on the realistic aircraft: two helices (payload ramp; gust + downdraft), a hold through payload steps and an updraft; per-axis space, position-weighted cost"
base_gains: optuna6r
seeds: [0]
search_space: per_axis
scenarios:
  - {scenario: ../scenarios/train_helix_climb_ramp.yaml, weight: 1.0}
  - {scenario: ../scenarios/train_helix_descend_gust.yaml, weight: 1.0}
  - {scenario: ../scenarios/train_hover_payload_gust.yaml, weight: 1.0}
cost: {position_max_weight: 20.0, position_rms_weight: 10.0, activity_weight: 0.05}
