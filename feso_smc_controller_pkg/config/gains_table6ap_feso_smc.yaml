# Gain set table6ap (feso_smc): table6 retargeted to the aircraft ardupilot_sitl_heli by
# scripts/retarget_gains.py (docs/plant.md, "The second airframe"). The gains are
# table6's; output_to_blade_pitch, trim_rad, the attitude u limits and the collective
# map are recomputed from ardupilot_sitl_heli's hover trim and quasi-steady b_real. Do not edit:
# regenerate.
attitude_controller:
  ros__parameters:
    controller_type: feso_smc
    gain_table: table6ap
    attitude:
      c: [52.0, 78.0, 65.0]
      epsilon: [0.35, 1.24, 0.71]
      k: [124.0, 128.0, 165.0]
      b0: [1.15, 0.32, 0.65]
      beta1: [74.0, 65.0, 145.0]
      beta2: [505.0, 61.0, 208.0]
      beta3: [64.0, 32.0, 51.0]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.74, 0.65, 1.45]
        delta_beta2_scale: [5.05, 0.61, 2.08]
        delta_beta3_scale: [0.64, 0.32, 0.51]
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
    gain_table: table6ap
    position:
      c: [87.0, 85.0, 91.0]
      epsilon: [1.25, 5.01, 2.32]
      k: [41.0, 65.0, 86.0]
      b0: [2.41, 0.79, 0.92]
      beta1: [30.0, 45.0, 96.0]
      beta2: [212.0, 79.0, 180.0]
      beta3: [101.0, 97.0, 82.0]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.3, 0.45, 0.96]
        delta_beta2_scale: [2.12, 0.79, 1.8]
        delta_beta3_scale: [1.01, 0.97, 0.82]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      u_min: [-8.0, -8.0, -3.0]
      u_max: [8.0, 8.0, 3.0]
      u_rate_max: [1000.0, 1000.0, 1000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [45.0, 46.0, 95.0]
      epsilon: [1.15, 1.12, 0.52]
      k: [101.0, 105.0, 56.0]
      b0: [7.21, 9.35, 1.27]
      beta1: [412.0, 105.0, 27.0]
      beta2: [124.0, 112.0, 53.0]
      beta3: [42.0, 45.0, 72.0]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [4.12, 1.05, 0.27]
        delta_beta2_scale: [1.24, 1.12, 0.53]
        delta_beta3_scale: [0.42, 0.45, 0.72]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      u_min: [-0.35, -0.35, -20.0]
      u_max: [0.35, 0.35, 20.0]
      u_rate_max: [2.0, 2.0, 200.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.09645602475988953, output_to_blade_pitch: 0.009236861382093987}
