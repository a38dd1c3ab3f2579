# User-style example for CI: a 4 s attitude run with the paper's 10 N*m moment pulse.
name: short_gust_test
description: "CI: 4 s attitude hold at 5 deg with a 10 N*m moment pulse on all axes at 1 s for 1 s"
duration_s: 4.0
mode: attitude
trajectory:
  type: attitude_step
  target_deg: [5.0, 5.0, 5.0]
disturbances:
  - {type: pulse, start_s: 1.0, width_s: 1.0, moment_nm: 10.0}
gains: table5
rates:
  physics_rate_hz: 1000.0
  attitude_rate_hz: 500.0
seed: 0
windows:
  disturbance: [1.0, 4.0]
