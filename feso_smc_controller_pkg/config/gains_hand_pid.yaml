# pid (the autopilot-style PID cascade, docs/control.md "pid"): a HAND-SET gain set, not a study.
# Derived from the plant's identified control effectiveness (the same identification the SMC
# files' b0 / output_to_blade_pitch carry: roll 417, pitch 308, yaw 175 rad/s^2 per rad of
# blade pitch; vertical 109 m/s^2 per rad of collective) and loop-separation rules:
# rate-loop bandwidth ~24 rad/s (rate_p = 24 / b), angle loop 5 rad/s (angle_p), I = 5 x P,
# no rate FF, velocity loop ~1 rad/s, position ~0.5 rad/s. The attitude numbers were picked
# from a 36-point hand grid (rate_p x {1,2,3} of 12/b, angle_p {3,5,8}, I/P {2,5}, FF/P {0,0.5})
# on paper_attitude_gust + realistic_attitude_gust, 15 s each (2026-12-24): the middle of the
# good region, not its edge (rate_p x3 lost the realistic profile). Trims: the hover trims of
# the same identification.
# docs/plugins.md: its keys are the pid type's declaration (plugins/pid.py), checked on load.
attitude_controller:
  ros__parameters:
    controller_type: pid
    gain_table: hand
    attitude:
      angle_p: [5.0, 5.0, 5.0]
      rate_max: [2.0, 2.0, 2.0]
      rate_p: [0.058, 0.078, 0.138]
      rate_i: [0.29, 0.39, 0.69]
      rate_d: [0.0, 0.0, 0.0]
      rate_ff: [0.0, 0.0, 0.0]
      rate_imax: [0.05, 0.05, 0.1]
      i_leak_min: [0.0, 0.0, 0.0]
      i_leak_per_s: [0.0, 0.0, 0.0]
      filt_t_hz: [0.0, 0.0, 0.0]
      filt_e_hz: [0.0, 0.0, 0.0]
      filt_d_hz: [20.0, 20.0, 20.0]
      trim_rad: [0.01115421, 0.0, 0.1647452]
position_controller:
  ros__parameters:
    controller_type: pid
    gain_table: hand
    position:
      pos_p: [0.5, 0.5, 1.0]
      vel_ff: [1.0, 1.0, 1.0]
    velocity:
      vel_p: [1.0, 1.0, 2.0]
      vel_i: [0.3, 0.3, 0.5]
      vel_d: [0.0, 0.0, 0.0]
      vel_imax: [2.0, 2.0, 4.0]
      filt_e_hz: [0.0, 0.0, 0.0]
      filt_d_hz: [5.0, 5.0, 5.0]
      accel_ff: [1.0, 1.0, 1.0]
    collective: {trim_rad: 0.1186795, per_accel: 0.0092}
