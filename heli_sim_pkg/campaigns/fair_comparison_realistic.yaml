# fair_comparison on the realistic aircraft profile (sensors, servos, rotor lag, delays).
# The flapping-lag draw (0.035-0.07 s: identified small helicopters) overrides the profile's
# 0.05 s rotor lag (scenario field, docs/aircraft.md).
name: fair_comparison_realistic
description: "714 randomised runs (102 per controller type) on scenarios none was tuned on, realistic profile (sensors, servos, delays)"
seed: 2026
replicates: 34
controllers: [smc, eso_smc, feso_smc, smc_bl, feso_smc_gyro, feso_smc_ro, pid]
reference_controller: smc
# every type with the gains its own tune.sh study found on this profile, each study run to the
# stop rule (issue 22, seventh session: gain set tracklag12r = issue 22 G's tracklag9r studies
# resumed to the rule; the same training set train/track_lag_judged_active_realistic.yaml,
# cost, per-axis space with the acceleration filter and stop rule for every type, each from its
# own newest set; smc and feso_smc_ro are tracklag11r's; each file's header has its curve):
# docs/results.md sec. 8, "The complete set run to the rule". The earlier sets: --gains
# tracklag9r (22 G, studies cut), track6r (issue 22), tracklag6r/7r/8r (22 C-E), optuna6r
# (issue 11); the attitude loop's second stage for smc and feso_smc_ro: --gains wind12rx.
# tracklag12r was tuned on the profile's cold estimator start; since the eighth session the
# profile starts it converged, and re-tuning smc and feso_smc_ro on that start moved their
# training costs by 1.2 % and 0.3 % (--gains conv13r; with a gust train added: conv14r;
# docs/results.md sec. 8, "The estimator's floor")
gains: [tracklag12r]
profiles: [realistic]
worst_runs: 3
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
