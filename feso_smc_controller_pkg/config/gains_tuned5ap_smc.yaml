# Gain set tuned5ap (smc): tuned5 retargeted to the aircraft ardupilot_sitl_heli by
# scripts/retarget_gains.py (docs/plant.md, "The second airframe"). The gains are
# tuned5's; output_to_blade_pitch, trim_rad, the attitude u limits and the collective
# map are recomputed from ardupilot_sitl_heli's hover trim and quasi-steady b_real. Do not edit:
# regenerate.
attitude_controller:
  ros__parameters:
    controller_type: smc
    gain_table: tuned5ap
    attitude:
      c: [50.0, 50.0, 50.0]
      epsilon: [1.0, 1.0, 1.0]
      k: [100.0, 100.0, 100.0]
      b0: [1.15, 0.32, 0.65]
      d_lower: [-35.0, -26.0, -30.0]
      d_upper: [35.0, 26.0, 30.0]
      u_min: [-470.9343560998579, -289.6666983268665, -125.04862818607972]
      u_max: [465.6714274293779, 289.6666983268665, 53.856949640448036]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
      output_to_blade_pitch: [0.0003203055173005299, 0.0005178365371870832, 0.003912678455887725]
      trim_rad: [0.0008428725451569419, 0.0, 0.13927507344198878]
position_controller:
  ros__parameters:
    controller_type: smc
    gain_table: tuned5ap
    collective: {trim_rad: 0.09645602475988953}
