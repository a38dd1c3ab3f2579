# Gain set table6ap (smc_bl): table6 retargeted to the aircraft ardupilot_sitl_heli by
# scripts/retarget_gains.py (docs/plant.md, "The second airframe"). The gains are
# table6's; output_to_blade_pitch, trim_rad, the attitude u limits and the collective
# map are recomputed from ardupilot_sitl_heli's hover trim and quasi-steady b_real. Do not edit:
# regenerate.
attitude_controller:
  ros__parameters:
    controller_type: smc_bl
    gain_table: table6ap
    attitude:
      c: [67.0, 81.0, 77.0]
      epsilon: [0.45, 1.56, 0.58]
      k: [156.0, 150.0, 170.0]
      b0: [1.55, 0.41, 0.58]
      d_lower: [-50.0, -20.0, -20.0]
      d_upper: [20.0, 20.0, 50.0]
      u_min: [-349.4029093644106, -226.081325523408, -140.1407040016411]
      u_max: [345.4981558346997, 226.081325523408, 60.356926321191764]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.88625, 0.539, 0.8895]
      output_to_blade_pitch: [0.00043171613201375774, 0.0006634780632709502, 0.003491313083715201]
      trim_rad: [0.0008428725451569419, 0.0, 0.13927507344198878]
position_controller:
  ros__parameters:
    controller_type: smc_bl
    gain_table: table6ap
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
      boundary_layer: [6.0385, 1.9675, 3.564]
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
      boundary_layer: [2.321, 1.7895, 3.0275]
    collective: {trim_rad: 0.09645602475988953, output_to_blade_pitch: 0.00901866780613901}
