# Gains of Table 5 of the paper, SMC column(s). Values from the paper except
# where marked. ROS 2 parameter file; also read by feso_smc_controller_pkg.core.load_gains().
#
attitude_controller:
  ros__parameters:
    controller_type: smc
    gain_table: "Table 5"
    attitude:
      c: [92.0, 114.0, 105.0]
      epsilon: [0.52, 2.15, 0.55]
      k: [187.0, 126.0, 209.0]
      b0: [1.54, 0.39, 0.65]
      d_lower: [-50.0, -20.0, -20.0]
      d_upper: [20.0, 20.0, 50.0]
      u_min: [-200.0, -200.0, -200.0]
      u_max: [200.0, 200.0, 200.0]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]  # 0 = sgn(), as in the paper
      # PLACEHOLDER: K = b0 / b_real from heli_sim_pkg identification; the integrator sets these.
      output_to_blade_pitch: [0.01, 0.01, 0.01]  # PLACEHOLDER (lat, lon, tail)
      trim_rad: [0.0, 0.0, 0.0]                  # PLACEHOLDER hover trim (lat, lon, tail)
