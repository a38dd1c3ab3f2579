# Gain set tuned5rap (feso_smc): tuned5r retargeted to the aircraft ardupilot_sitl_heli by
# scripts/retarget_gains.py (docs/plant.md, "The second airframe"). The gains are
# tuned5r's; output_to_blade_pitch, trim_rad, the attitude u limits and the collective
# map are recomputed from ardupilot_sitl_heli's hover trim and quasi-steady b_real. Do not edit:
# regenerate.
attitude_controller:
  ros__parameters:
    controller_type: feso_smc
    gain_table: tuned5rap
    attitude:
      c: [10.0, 10.0, 10.0]
      epsilon: [0.2, 0.2, 0.2]
      k: [20.0, 20.0, 20.0]
      b0: [1.15, 0.32, 0.65]
      beta1: [60.0, 60.0, 60.0]
      beta2: [84.85281, 120.0, 120.0]
      beta3: [150.4241, 252.9822, 252.9822]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.6, 0.6, 0.6]
        delta_beta2_scale: [0.8485281, 1.2, 1.2]
        delta_beta3_scale: [1.504241, 2.529822, 2.529822]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      u_min: [-470.9343560998579, -289.6666983268665, -125.04862818607972]
      u_max: [465.6714274293779, 289.6666983268665, 53.856949640448036]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
      output_to_blade_pitch: [0.0003203055173005299, 0.0005178365371870832, 0.003912678455887725]
      trim_rad: [0.0008428725451569419, 0.0, 0.13927507344198878]
position_controller:
  ros__parameters:
    controller_type: feso_smc
    gain_table: tuned5rap
    collective: {trim_rad: 0.09645602475988953}
