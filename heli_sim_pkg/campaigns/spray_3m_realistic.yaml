# Low spraying passes (issue 26, the ground): 100 randomised runs (20 per controller type) of a
# 3 m spraying pass in a random crosswind and Dryden turbulence on the realistic aircraft, each
# type with its optuna6r gains. A run whose skids touch the ground is a row `crashed` (a failure,
# like a divergence). About 2 min on 2 cores (busy).
name: spray_3m_realistic
description: "100 runs: 3 m spraying pass in random crosswind and turbulence, every controller type (realistic)"
seed: 7
replicates: 20
controllers: [smc, eso_smc, feso_smc, smc_bl, feso_smc_gyro]
reference_controller: smc
gains: [optuna6r]
profiles: [realistic]
worst_runs: 1
scenarios:
  - scenario: scenarios/spray_pass_3m.yaml
    family: spray_3m
    window: spraying
    randomize:
      - {name: steady_wind_ned_m_s, target: "disturbances[type=steady_wind].wind_ned_m_s", distribution: uniform, low: [-6.0, -6.0, 0.0], high: [6.0, 6.0, 0.5]}
      - {name: dryden_w20_m_s, target: "disturbances[type=dryden].wind_speed_20ft_m_s", distribution: uniform, low: 3.0, high: 15.0}
