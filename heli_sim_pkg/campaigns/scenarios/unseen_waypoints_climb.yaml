# Check family of issue 22 (no tuning saw it): a climbing, turning waypoint path (minimum-jerk
# legs of 4 s, 12 m apart, up to 6 m higher) with a 1-cos gust and a moment pulse on every axis.
# Used by campaigns/fair_comparison_realistic_unseen.yaml, which draws its gust, pulse, start
# height and rotor lag.
name: unseen_waypoints_climb
description: "Check family: waypoint square climbing 6 m (4-s legs), 1-cos gust and a moment pulse on all axes"
duration_s: 18.0
mode: trajectory
trajectory:
  type: waypoints
  waypoints:
    - {t_s: 0.0, position_ned: [0.0, 0.0, -20.0]}
    - {t_s: 2.0, position_ned: [0.0, 0.0, -20.0]}
    - {t_s: 6.0, position_ned: [12.0, 0.0, -22.0]}
    - {t_s: 10.0, position_ned: [12.0, 12.0, -26.0]}
    - {t_s: 14.0, position_ned: [0.0, 12.0, -24.0]}
    - {t_s: 18.0, position_ned: [0.0, 0.0, -20.0]}
disturbances:
  - {type: gust_1cos, amplitude_ned_m_s: [2.0, -2.0, 1.5], start_s: 5.0, duration_s: 2.0, shape: full}
  - {type: pulse, start_s: 9.0, width_s: 1.0, moment_nm: 5.0, axes: [x, y, z]}
initial_state:
  position_ned: [0.0, 0.0, -20.0]
  yaw_deg: 0.0
gains: optuna6r
seed: 0
windows:
  path: [2.0, end]
