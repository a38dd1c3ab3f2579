# Gain set track6rap (smc): track6r retargeted to the aircraft ardupilot_sitl_heli by
# scripts/retarget_gains.py (docs/plant.md, "The second airframe"). The gains are
# track6r's; output_to_blade_pitch, trim_rad, the attitude u limits and the collective
# map are recomputed from ardupilot_sitl_heli's hover trim and quasi-steady b_real. Do not edit:
# regenerate.
attitude_controller:
  ros__parameters:
    controller_type: smc
    gain_table: track6rap
    attitude:
      c: [12.19624, 12.19624, 12.19624]
      epsilon: [0.02873026, 0.02873026, 0.02873026]
      k: [14.72805, 14.72805, 14.72805]
      b0: [1.15, 0.32, 0.65]
      d_lower: [-2.67658, -1.988316, -2.294212]
      d_upper: [2.67658, 1.988316, 2.294212]
      u_min: [-470.9343560998579, -289.6666983268665, -125.04862818607972]
      u_max: [465.6714274293779, 289.6666983268665, 53.856949640448036]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
      output_to_blade_pitch: [0.0003203055173005299, 0.0005178365371870832, 0.003912678455887725]
      trim_rad: [0.0008428725451569419, 0.0, 0.13927507344198878]
position_controller:
  ros__parameters:
    controller_type: smc
    gain_table: track6rap
    position:
      c: [0.1517198, 0.1517198, 1.783998]
      epsilon: [0.001971278, 0.001971278, 0.003916871]
      k: [0.2074657, 0.2074657, 1.593696]
      b0: [2.41, 0.79, 0.92]
      d_lower: [-0.03166754, -0.07506382, -0.1873991]
      d_upper: [0.03166754, 0.07506382, 0.1873991]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [4.637802, 4.637802, 3.400165]
      epsilon: [0.04651837, 0.04651837, 0.06991679]
      k: [1.896087, 1.896087, 3.921758]
      b0: [7.21, 9.35, 1.27]
      d_lower: [-1.021025, -2.420207, -31.22627]
      d_upper: [1.021025, 2.420207, 31.22627]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.09645602475988953, output_to_blade_pitch: 0.009236861382093987}
