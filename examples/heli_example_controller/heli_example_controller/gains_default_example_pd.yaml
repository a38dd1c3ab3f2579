# example_pd's default gains (hand-set from the pid set's loop design, docs/plugins.md).
attitude_controller:
  ros__parameters:
    controller_type: example_pd
    attitude:
      kp: [0.29, 0.39, 0.69]
      kd: [0.058, 0.078, 0.138]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: example_pd
    position:
      kp: [0.5, 0.5, 2.0]
      kd: [1.0, 1.0, 2.0]
    collective: {trim_rad: 0.1186795, per_accel: 0.0092}
