# fair_comparison_realistic_ap in small (2 draws per family and controller), for the demo's
# --quick: the same three families and draws on the second airframe (plant.aircraft
# ardupilot_sitl_heli, profile realistic_ap; the payloads and pulse moments scaled by the
# aircraft file's rules, the winds flown as drawn: fair_comparison_realistic_ap.yaml says how).
# Gains: trackap7r, the set tuned on this airframe by the study rules (docs/plant.md, "Tuning on it").
name: fair_comparison_realistic_ap_quick
description: "42 randomised runs (6 per controller type): fair_comparison_realistic_ap in small, for run_demo.sh --quick"
seed: 2026
replicates: 2
controllers: [smc, eso_smc, feso_smc, smc_bl, feso_smc_gyro, feso_smc_ro, pid]
reference_controller: smc
gains: [trackap7r]
profiles: [realistic_ap]
worst_runs: 3
randomize:
  - {name: aircraft, target: plant.aircraft, distribution: choice, values: [ardupilot_sitl_heli]}
scenarios:
  # 1-cos wind gusts (the training sets only have rectangular moment pulses)
  - scenario: scenarios/attitude_wind_gust.yaml
    family: wind_gust
    window: disturbance
    randomize:
      - {name: gust_scale, target: "disturbances[0].amplitude_ned_m_s", op: scale, distribution: uniform, low: 0.5, high: 1.5}
      - {name: gust_start_s, target: "disturbances[0].start_s", distribution: uniform, low: 2.5, high: 4.0}
      - {name: gust_duration_s, target: "disturbances[0].duration_s", distribution: loguniform, low: 0.5, high: 3.0}
      - {name: gust_shape, target: "disturbances[0].shape", distribution: choice, values: [full, ramp]}
  # spraying in Dryden turbulence and a steady wind (never in training)
  - scenario: spray_dryden_hover
    family: spraying_turbulence
    duration_s: 15.0
    window: spraying
    randomize:
      - {name: steady_wind_ned_m_s, target: "disturbances[type=steady_wind].wind_ned_m_s", distribution: uniform, low: [-6.0, -6.0, 0.0], high: [6.0, 6.0, 0.5]}
      - {name: dryden_w20_m_s, target: "disturbances[type=dryden].wind_speed_20ft_m_s", distribution: uniform, low: 3.0, high: 15.0}
      - {name: spray_flow_kg_s, target: "disturbances[type=payload_ramp].flow_rate_kg_s", distribution: loguniform, low: 0.1, high: 1.0}
      - {name: spray_start_s, target: "disturbances[type=payload_ramp].start_s", distribution: uniform, low: 6.0, high: 10.0}
  # figure-8 variants (size, period, pulse, payload, flapping lag)
  - scenario: tuned_figure8
    family: figure8_variants
    duration_s: 15.0
    randomize:
      - {name: size_x_m, target: trajectory.size_x_m, distribution: uniform, low: 20.0, high: 50.0}
      - {name: period_s, target: trajectory.period_s, distribution: uniform, low: 30.0, high: 60.0}
      - {name: pulse_moment_nm, target: "disturbances[0].moment_nm", distribution: uniform, low: 3.0, high: 12.0}
      - {name: pulse_start_s, target: "disturbances[0].start_s", distribution: uniform, low: 3.0, high: 8.0}
      - {name: pulse_width_s, target: "disturbances[0].width_s", distribution: uniform, low: 0.5, high: 4.0}
      - {name: pulse_axes, target: "disturbances[0].axes", distribution: choice, values: [[x], [y], [z], [x, y], [x, y, z]]}
      - {name: payload_mass_kg, target: "disturbances[1].mass_kg", distribution: uniform, low: 12.0, high: 28.0}
      - {name: payload_start_s, target: "disturbances[1].start_s", distribution: uniform, low: 9.0, high: 13.0}
      - {name: flapping_lag_s, target: plant.flapping_time_constant_s, distribution: loguniform, low: 0.035, high: 0.07}
