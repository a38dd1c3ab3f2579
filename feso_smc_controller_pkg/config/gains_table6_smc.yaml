# Gains of Table 6 of the paper, SMC column(s). Values from the paper except
# where marked. ROS 2 parameter file; also read by feso_smc_controller_pkg.core.load_gains().
#
attitude_controller:
  ros__parameters:
    controller_type: smc
    gain_table: "Table 6"
    attitude:
      c: [67.0, 81.0, 77.0]
      epsilon: [0.45, 1.56, 0.58]
      k: [156.0, 150.0, 170.0]
      b0: [1.55, 0.41, 0.58]
      d_lower: [-50.0, -20.0, -20.0]
      d_upper: [20.0, 20.0, 50.0]
      u_min: [-200.0, -200.0, -200.0]
      u_max: [200.0, 200.0, 200.0]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]  # 0 = sgn(), as in the paper
      # PLACEHOLDER: K = b0 / b_real from heli_sim_pkg identification; the integrator sets these.
      output_to_blade_pitch: [0.01, 0.01, 0.01]  # PLACEHOLDER (lat, lon, tail)
      trim_rad: [0.0, 0.0, 0.0]                  # PLACEHOLDER hover trim (lat, lon, tail)

position_controller:
  ros__parameters:
    controller_type: smc
    gain_table: "Table 6"
    position:
      c: [99.0, 121.0, 110.0]
      epsilon: [0.77, 4.35, 1.28]
      k: [57.0, 60.0, 98.0]
      b0: [1.25, 0.84, 0.87]
      d_lower: [-60.0, -50.0, -40.0]
      d_upper: [180.0, 20.0, 100.0]
      u_min: [-8.0, -8.0, -3.0]
      u_max: [8.0, 8.0, 3.0]
      u_rate_max: [1000.0, 1000.0, 1000.0]
      boundary_layer: [0.0, 0.0, 0.0]  # 0 = sgn(), as in the paper
    velocity:
      c: [52.0, 57.0, 72.0]
      epsilon: [1.42, 0.79, 0.55]
      k: [121.0, 136.0, 52.0]
      b0: [7.22, 9.45, 1.24]
      d_lower: [-10.0, -20.0, -70.0]
      d_upper: [80.0, 50.0, 50.0]
      u_min: [-0.35, -0.35, -20.0]
      u_max: [0.35, 0.35, 20.0]
      u_rate_max: [2.0, 2.0, 200.0]
      boundary_layer: [0.0, 0.0, 0.0]  # 0 = sgn(), as in the paper
    collective:
      trim_rad: 0.1                # PLACEHOLDER hover collective
      output_to_blade_pitch: 0.01  # PLACEHOLDER rad per unit of the vertical velocity-loop output
