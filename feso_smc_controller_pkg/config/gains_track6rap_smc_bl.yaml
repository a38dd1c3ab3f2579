# Gain set track6rap (smc_bl): track6r retargeted to the aircraft ardupilot_sitl_heli by
# scripts/retarget_gains.py (docs/plant.md, "The second airframe"). The gains are
# track6r's; output_to_blade_pitch, trim_rad, the attitude u limits and the collective
# map are recomputed from ardupilot_sitl_heli's hover trim and quasi-steady b_real. Do not edit:
# regenerate.
attitude_controller:
  ros__parameters:
    controller_type: smc_bl
    gain_table: track6rap
    attitude:
      c: [6.968036, 6.968036, 6.968036]
      epsilon: [0.1748004, 0.1748004, 0.1748004]
      k: [3.789484, 3.789484, 3.789484]
      b0: [1.15, 0.32, 0.65]
      d_lower: [-18.90589, -14.04438, -16.20505]
      d_upper: [18.90589, 14.04438, 16.20505]
      u_min: [-470.9343560998579, -289.6666983268665, -125.04862818607972]
      u_max: [465.6714274293779, 289.6666983268665, 53.856949640448036]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.5308892, 0.3951503, 0.4554787]
      output_to_blade_pitch: [0.0003203055173005299, 0.0005178365371870832, 0.003912678455887725]
      trim_rad: [0.0008428725451569419, 0.0, 0.13927507344198878]
position_controller:
  ros__parameters:
    controller_type: smc_bl
    gain_table: track6rap
    position:
      c: [1.276748, 1.276748, 0.3279409]
      epsilon: [0.01156858, 0.01156858, 0.004862067]
      k: [1.16218, 1.16218, 3.09546]
      b0: [2.41, 0.79, 0.92]
      d_lower: [-0.01372702, -0.03253812, -0.1120905]
      d_upper: [0.01372702, 0.03253812, 0.1120905]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.001294087, 0.002662123, 0.01678869]
    velocity:
      c: [1.874056, 1.874056, 2.648924]
      epsilon: [0.01497033, 0.01497033, 0.1180779]
      k: [4.535016, 4.535016, 6.500475]
      b0: [7.21, 9.35, 1.27]
      d_lower: [-1.148481, -2.722324, -30.12479]
      d_upper: [1.148481, 2.722324, 30.12479]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.3293505, 0.774094, 0.7583006]
    collective: {trim_rad: 0.09645602475988953, output_to_blade_pitch: 0.009236861382093987}
