# User-style example: hover while spraying in light turbulence.
# Mean wind 5 m/s from the south (blowing north), light Dryden turbulence (W20 = 7.7 m/s,
# 15 kt) with V = 5 m/s (the mean wind past the hovering aircraft) at 10 m; the tank
# empties at 0.25 kg/s from 10 s (30 -> 15 kg in 60 s).
name: spray_dryden_hover
description: "Example: 80 s hover at 10 m in 5 m/s wind with light Dryden turbulence while spraying 30->15 kg"
duration_s: 80.0
mode: trajectory
trajectory:
  type: hover_hold
disturbances:
  - {type: steady_wind, wind_ned_m_s: [5.0, 0.0, 0.0]}
  - {type: dryden, airspeed_m_s: 5.0, altitude_m: 10.0, wind_speed_20ft_m_s: 7.7, heading_deg: 0.0}
  - {type: payload_ramp, start_s: 10.0, flow_rate_kg_s: 0.25}
initial_state:
  position_ned: [0.0, 0.0, -10.0]
  yaw_deg: 0.0
gains: tuned6   # the paper's table6 limit-cycles in hover on this plant (13 m): docs/results.md
seed: 42
windows:
  settle: [0.0, 10.0]
  spraying: [10.0, 70.0]
  empty: [70.0, end]
