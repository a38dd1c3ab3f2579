# Training set of issue 22 (track_realistic.yaml) on the second airframe (issue 26): the same
# three scenarios, cost and per-axis search space, flown on plant.aircraft ardupilot_sitl_heli
# (campaigns/scenarios/train_*_ap.yaml: the same files with the aircraft set; their payload
# events scaled by the aircraft file's payload rule). Base: track6rap (track6r retargeted to the
# airframe by scripts/retarget_gains.py). Tune with --profile realistic_ap (the airframe's own
# realistic profile) and the stop rule: scripts/tune.sh ... --until-converged 0.01.
name: track_realistic_ap
description: "track_realistic on the 4.54 kg ArduPilot SITL airframe: two helices (payload ramp; gust + downdraft), a hold through payload steps and an updraft"
base_gains: track6rap
seeds: [0]
search_space: per_axis
scenarios:
  - {scenario: ../scenarios/train_helix_climb_ramp_ap.yaml, weight: 1.0}
  - {scenario: ../scenarios/train_helix_descend_gust_ap.yaml, weight: 1.0}
  - {scenario: ../scenarios/train_hover_payload_gust_ap.yaml, weight: 1.0}
cost: {position_max_weight: 20.0, position_rms_weight: 10.0, activity_weight: 0.05}
