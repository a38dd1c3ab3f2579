# Gain set track6rap (feso_smc_gyro): track6r retargeted to the aircraft ardupilot_sitl_heli by
# scripts/retarget_gains.py (docs/plant.md, "The second airframe"). The gains are
# track6r's; output_to_blade_pitch, trim_rad, the attitude u limits and the collective
# map are recomputed from ardupilot_sitl_heli's hover trim and quasi-steady b_real. Do not edit:
# regenerate.
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_gyro
    gain_table: track6rap
    attitude:
      c: [23.93624, 23.93624, 23.93624]
      epsilon: [0.0499423, 0.0499423, 0.0499423]
      k: [4.119985, 4.119985, 4.119985]
      b0: [1.15, 0.32, 0.65]
      beta1: [4.191082, 4.191082, 4.191082]
      beta2: [0.4140151, 0.5855056, 0.5855056]
      beta3: [0.05126752, 0.08622134, 0.08622134]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.01086399, 0.01086399, 0.01086399]
        delta_beta2_scale: [0.001073197, 0.00151773, 0.00151773]
        delta_beta3_scale: [0.000132894, 0.0002235003, 0.0002235003]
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
    controller_type: feso_smc_gyro
    gain_table: track6rap
    position:
      c: [2.428811, 2.428811, 0.5244783]
      epsilon: [0.003160724, 0.003160724, 0.01756227]
      k: [0.2184075, 0.2184075, 1.862558]
      b0: [2.41, 0.79, 0.92]
      beta1: [2.626753, 2.626753, 0.415149]
      beta2: [0.2299943, 0.2299943, 0.005744954]
      beta3: [0.02122725, 0.02122725, 8.380075e-05]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.09546028, 0.09546028, 0.002724988]
        delta_beta2_scale: [0.008358349, 0.008358349, 3.770919e-05]
        delta_beta3_scale: [0.0007714311, 0.0007714311, 5.500581e-07]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [2.467473, 2.467473, 3.989763]
      epsilon: [0.1629894, 0.1629894, 0.03134476]
      k: [10.60384, 10.60384, 11.40859]
      b0: [7.21, 9.35, 1.27]
      beta1: [15.10912, 15.10912, 58.72601]
      beta2: [7.609515, 7.609515, 114.9581]
      beta3: [4.039742, 4.039742, 237.2071]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.3339514, 0.3339514, 0.8330719]
        delta_beta2_scale: [0.1681904, 0.1681904, 1.630766]
        delta_beta3_scale: [0.08928898, 0.08928898, 3.364958]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.09645602475988953, output_to_blade_pitch: 0.009236861382093987}
