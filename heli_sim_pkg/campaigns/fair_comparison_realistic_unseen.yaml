# Families no tuning saw, for checking the verdict of fair_comparison_realistic (issue 22): other
# rotor lags than the training's (the realistic profile's 0.05 s) and the fair comparison's
# (0.035-0.07 s), disturbances on several axes at once, other paths and heights.
name: fair_comparison_realistic_unseen
description: "Check families no tuning saw (realistic profile): slow/fast rotors, disturbances on every axis, waypoint paths, other heights"
seed: 2031
replicates: 20
controllers: [smc, eso_smc, feso_smc, smc_bl, feso_smc_gyro, feso_smc_ro, pid]
reference_controller: smc
# every type with its study run to the stop rule (gain set tracklag12r, as
# fair_comparison_realistic; docs/results.md sec. 8, "The complete set run to the rule"); the
# earlier sets: --gains tracklag9r, track6r etc.
gains: [tracklag12r]
profiles: [realistic]
worst_runs: 2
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
