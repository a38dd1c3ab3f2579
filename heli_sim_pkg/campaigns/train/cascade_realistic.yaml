# Training set for the whole cascade on the realistic profile (scripts/tune.sh --profile
# realistic --train heli_sim_pkg/campaigns/train/cascade_realistic.yaml). The same position/yaw
# steps as train/cascade.yaml; the base is each type's optuna6r_base set (its attitude-loop
# study on the realistic aircraft + the tuned6r outer loops), so the study tunes the outer loops
# from there, with the same rule and budget for every type. 30 trials, seed 7, batch 4 give the
# shipped optuna6r (tested). Until 2026-12-20 this file named the base optuna6r, which the
# study's own result had replaced (the optuna6r headers name this file at sha1 9b72a791e3b6).
name: cascade_realistic
description: "Cascade on the realistic aircraft: smoothed position/yaw steps with a 5 N*m pulse and a payload step, seed 0 (optuna6r_base)"
base_gains: optuna6r_base
seeds: [0]
scenarios:
  - {scenario: ../scenarios/train_position_steps.yaml, weight: 1.0}
