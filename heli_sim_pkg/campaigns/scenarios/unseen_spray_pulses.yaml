# Check family of issue 22 (no tuning saw it): spraying in Dryden turbulence and a steady wind
# as spray_dryden_hover, at another height, with moment and vertical-force pulses on every axis
# while the tank empties. Used by campaigns/fair_comparison_realistic_unseen.yaml.
name: unseen_spray_pulses
description: "Check family: spraying hover at 25 m in wind and Dryden turbulence with moment pulses on all axes and a vertical force pulse"
duration_s: 16.0
mode: trajectory
trajectory:
  type: hover_hold
disturbances:
  - {type: steady_wind, wind_ned_m_s: [4.0, 2.0, 0.0]}
  - {type: dryden, airspeed_m_s: 5.0, altitude_m: 25.0, wind_speed_20ft_m_s: 7.7, heading_deg: 0.0}
  - {type: payload_ramp, start_s: 3.0, flow_rate_kg_s: 0.5}
  - {type: pulse, start_s: 7.0, width_s: 1.5, moment_nm: 4.0, axes: [x, y, z]}
  - {type: pulse, start_s: 11.0, width_s: 1.0, force_n: 60.0, axes: [z]}
initial_state:
  position_ned: [0.0, 0.0, -25.0]
  yaw_deg: 0.0
gains: optuna6r
seed: 0
windows:
  spraying: [3.0, end]
