# Campaign base scenario (issue 26, the ground): a 20 m spraying pass at 3 m altitude (an
# agricultural helicopter works at 2-5 m) at 1 m/s, in a 5 m/s crosswind with light Dryden
# turbulence, spraying 0.25 kg/s from 10 s, on the realistic aircraft. A touch of the ground
# (z = 0, skids 0.40 m below the CG) ends a run as crashed.
name: spray_pass_3m
description: "20 m spraying pass at 3 m and 1 m/s, 5 m/s crosswind, light Dryden turbulence, spraying from 10 s (realistic)"
duration_s: 20.0
mode: trajectory
trajectory:
  type: waypoints
  waypoints:
    - {t_s: 0.0, position_ned: [0.0, 0.0, -3.0]}
    - {t_s: 20.0, position_ned: [20.0, 0.0, -3.0]}
disturbances:
  - {type: steady_wind, wind_ned_m_s: [0.0, 5.0, 0.0]}
  - {type: dryden, airspeed_m_s: 5.0, altitude_m: 3.0, wind_speed_20ft_m_s: 7.7, heading_deg: 90.0}
  - {type: payload_ramp, start_s: 10.0, flow_rate_kg_s: 0.25}
initial_state:
  position_ned: [0.0, 0.0, -3.0]
  yaw_deg: 0.0
ground:
  height_m: 0.0
plant:
  profile: realistic
gains: optuna6r
seed: 42
windows:
  spraying: [10.0, 20.0]
