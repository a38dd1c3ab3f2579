# Training scenario (issue 22, seventh session): attitude hold through sharp-edged wind steps
# on several axes at once. Why: the fair comparisons judge attitude through a 1-cos wind gust
# (attitude_wind_gust, one shape, horizontal), which the one attitude run of the training sets (a
# body-moment pulse) does not resemble; a wind acts through the rotor's flapping and the
# fuselage drag, with a lag and a frequency content a moment pulse does not have. Steps
# (steady_wind on/off), not the 1-cos shape, and with a vertical component, so no training run
# is a draw of the judged family (test_campaign checks the signatures).
name: train_attitude_wind_steps
description: "Attitude hold at 5 deg through three sharp-edged wind steps (N-E, E-down, S-W-up) between 1.5 and 6 s"
duration_s: 7.5
mode: attitude
trajectory:
  type: attitude_step
  target_deg: [5.0, 5.0, 5.0]
disturbances:
  - {type: steady_wind, wind_ned_m_s: [6.0, 3.0, 0.0], start_s: 1.5, end_s: 3.0}
  - {type: steady_wind, wind_ned_m_s: [0.0, -7.0, 1.5], start_s: 3.0, end_s: 4.5}
  - {type: steady_wind, wind_ned_m_s: [-5.0, -4.0, -1.0], start_s: 4.5, end_s: 6.0}
initial_state:
  position_ned: [0.0, 0.0, -10.0]
  yaw_deg: 0.0
gains: tuned5
seed: 0
windows:
  disturbance: [1.5, 7.5]
