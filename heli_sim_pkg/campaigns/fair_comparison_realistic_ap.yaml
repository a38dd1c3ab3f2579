# fair_comparison_realistic on the second airframe (issue 26): the same three families and
# draws, flown on plant.aircraft ardupilot_sitl_heli (the 4.54 kg ArduPilot SITL helicopter,
# docs/plant.md "The second airframe") with its own realistic profile (realistic_ap: its 0.068 s
# rotor lag, the same servos and sensors). The aircraft is set on every run by the randomised
# parameter `aircraft` (a one-value choice: a constant; every parameter has its own random
# stream, so the other draws equal the
# ALIGN spec's at the same seed). Payload masses (spray_flow_kg_s, payload_mass_kg, the events)
# are the ALIGN's, scaled by the aircraft file's payload rule (each the same fraction of the
# 4.54 kg as of the 30 kg); the figure-8's pulse_moment_nm (3-12 N m) is the ALIGN's too, scaled
# axis by axis by the inertia ratio (disturbance_loads rule: the ALIGN's angular accelerations);
# the winds and turbulence draws are air velocities and fly as drawn. The ALIGN spec's 34
# replicates and seven types (pid since issue 26 D: its track6rap file is track6r's retargeted by
# b_real; 12 replicates and six types before, 2026-12-24).
# Gains (since issue 26's tenth session): trackap7r, every type tuned on this airframe by the
# study rules on the converged estimator start of realistic_ap, each study to the stop rule
# (eso_smc to its 800 maximum), each type's file the lowest training cost of that study's best
# and its trackap6r file (scripts/tune_study.py pick; docs/plant.md "Tuning on it"). Also:
# --gains trackap6r (the cold-start studies, three cut), track6rap (the ALIGN's track6r
# retargeted, untuned here). The demo flies this spec beside fair_comparison_realistic and says
# which verdicts hold on both airframes.
name: fair_comparison_realistic_ap
description: "714 randomised runs (102 per controller type) of fair_comparison_realistic on the 4.54 kg ArduPilot SITL airframe, realistic_ap profile"
seed: 2026
replicates: 34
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
