# fair_comparison_realistic_unseen on the second airframe (issue 26, tenth session): the same
# families no tuning saw and the same draws (every parameter its own random stream; the aircraft
# a one-value draw), flown on plant.aircraft ardupilot_sitl_heli with its realistic_ap profile.
# The rotor-lag draws are the ALIGN spec's (0.08-0.12 s slow, 0.02-0.035 s fast: slow and fast for
# both rotors, 0.05 s and 0.068 s); pulse moments and the vertical force pulse are the ALIGN's,
# flown scaled by the aircraft file's disturbance_loads rule (the same angular and linear
# accelerations), payloads by its payload rule, winds as drawn (fair_comparison_realistic_ap.yaml
# says how). Gains: trackap7r (docs/plant.md, "Tuning on it again"), to pair with the ALIGN
# spec's tracklag12r in `scripts/tune_study.py verdict --airframes`.
name: fair_comparison_realistic_unseen_ap
description: "fair_comparison_realistic_unseen on the 4.54 kg ArduPilot SITL airframe (families no tuning saw), realistic_ap profile"
seed: 2031
replicates: 20
controllers: [smc, eso_smc, feso_smc, smc_bl, feso_smc_gyro, feso_smc_ro, pid]
reference_controller: smc
gains: [trackap7r]
profiles: [realistic_ap]
worst_runs: 2
randomize:
  - {name: aircraft, target: plant.aircraft, distribution: choice, values: [ardupilot_sitl_heli]}
scenarios:
  # the figure-8 with a slow rotor (0.08-0.12 s), the pulse on every axis, flown 5-40 m up
  - scenario: tuned_figure8
    family: figure8_slow_rotor_all_axes
    label: figure8_slow_rotor_all_axes
    duration_s: 15.0
    randomize:
      - {name: flapping_lag_s, target: plant.flapping_time_constant_s, distribution: loguniform, low: 0.08, high: 0.12}
      - {name: pulse_moment_nm, target: "disturbances[0].moment_nm", distribution: uniform, low: 3.0, high: 8.0}
      - {name: pulse_start_s, target: "disturbances[0].start_s", distribution: uniform, low: 3.0, high: 8.0}
      - {name: pulse_width_s, target: "disturbances[0].width_s", distribution: uniform, low: 0.5, high: 3.0}
      # the aircraft and the path's start together (one draw into both: before 2026-12-24 only
      # the aircraft moved, and every run's headline error was its climb to the path, 0.5-26 m)
      - {name: start_height_ned_m, target: ["initial_state.position_ned", "trajectory.start_ned"], distribution: uniform, low: [-0.01, -0.01, -40.0], high: [0.01, 0.01, -5.0]}
  # a climbing waypoint square (straight legs, stops) with a 1-cos gust and a moment pulse on
  # every axis; rotor lag 0.02-0.12 s
  - scenario: scenarios/unseen_waypoints_climb.yaml
    family: waypoints_multi_axis
    randomize:
      - {name: gust_ned_m_s, target: "disturbances[0].amplitude_ned_m_s", distribution: uniform, low: [-3.0, -3.0, -2.0], high: [3.0, 3.0, 2.0]}
      - {name: gust_start_s, target: "disturbances[0].start_s", distribution: uniform, low: 3.0, high: 12.0}
      - {name: pulse_moment_nm, target: "disturbances[1].moment_nm", distribution: uniform, low: 2.0, high: 8.0}
      - {name: pulse_start_s, target: "disturbances[1].start_s", distribution: uniform, low: 3.0, high: 14.0}
      - {name: flapping_lag_s, target: plant.flapping_time_constant_s, distribution: loguniform, low: 0.02, high: 0.12}
  # spraying at 25 m with moment pulses on every axis and a vertical force pulse; a fast rotor
  # (0.02-0.035 s)
  - scenario: scenarios/unseen_spray_pulses.yaml
    family: spray_multi_axis_fast_rotor
    window: spraying
    randomize:
      - {name: steady_wind_ned_m_s, target: "disturbances[type=steady_wind].wind_ned_m_s", distribution: uniform, low: [-6.0, -6.0, -0.5], high: [6.0, 6.0, 0.5]}
      - {name: dryden_w20_m_s, target: "disturbances[type=dryden].wind_speed_20ft_m_s", distribution: uniform, low: 3.0, high: 15.0}
      - {name: pulse_moment_nm, target: "disturbances[3].moment_nm", distribution: uniform, low: 2.0, high: 6.0}
      - {name: force_pulse_n, target: "disturbances[4].force_n", distribution: uniform, low: -80.0, high: 80.0}
      - {name: flapping_lag_s, target: plant.flapping_time_constant_s, distribution: loguniform, low: 0.02, high: 0.035}
