# Gain set table5ap (smc_bl): table5 retargeted to the aircraft ardupilot_sitl_heli by
# scripts/retarget_gains.py (docs/plant.md, "The second airframe"). The gains are
# table5's; output_to_blade_pitch, trim_rad, the attitude u limits and the collective
# map are recomputed from ardupilot_sitl_heli's hover trim and quasi-steady b_real. Do not edit:
# regenerate.
attitude_controller:
  ros__parameters:
    controller_type: smc_bl
    gain_table: table5ap
    attitude:
      c: [92.0, 114.0, 105.0]
      epsilon: [0.52, 2.15, 0.55]
      k: [187.0, 126.0, 209.0]
      b0: [1.54, 0.39, 0.65]
      d_lower: [-50.0, -20.0, -20.0]
      d_upper: [20.0, 20.0, 50.0]
      u_min: [-351.6717594252185, -237.67523965281353, -125.04862818607972]
      u_max: [347.7416503531068, 237.67523965281353, 53.856949640448036]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.888, 0.55375, 0.88875]
      output_to_blade_pitch: [0.00042893086664592706, 0.0006311132796967576, 0.003912678455887725]
      trim_rad: [0.0008428725451569419, 0.0, 0.13927507344198878]
position_controller:
  ros__parameters:
    controller_type: smc_bl
    gain_table: table5ap
    collective: {trim_rad: 0.09645602475988953}
