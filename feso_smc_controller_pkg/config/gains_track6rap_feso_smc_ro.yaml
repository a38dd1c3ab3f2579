# Gain set track6rap (feso_smc_ro): track6r retargeted to the aircraft ardupilot_sitl_heli by
# scripts/retarget_gains.py (docs/plant.md, "The second airframe"). The gains are
# track6r's; output_to_blade_pitch, trim_rad, the attitude u limits and the collective
# map are recomputed from ardupilot_sitl_heli's hover trim and quasi-steady b_real. Do not edit:
# regenerate.
attitude_controller:
  ros__parameters:
    controller_type: feso_smc_ro
    gain_table: track6rap
    attitude:
      observer_order: reduced
      c: [14.01095, 14.01095, 14.01095]
      epsilon: [0.01025628, 0.01025628, 0.01025628]
      k: [13.21211, 13.21211, 13.21211]
      b0: [1.15, 0.32, 0.65]
      beta1: [2.7168, 2.7168, 2.7168]
      beta2: [0.1739719, 0.2460334, 0.2460334]
      beta3: [0.01396486, 0.02348601, 0.02348601]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.03661627, 0.03661627, 0.03661627]
        delta_beta2_scale: [0.002344745, 0.003315972, 0.003315972]
        delta_beta3_scale: [0.0001882145, 0.0003165379, 0.0003165379]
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
    controller_type: feso_smc_ro
    gain_table: track6rap
    position:
      observer_order: reduced
      c: [1.081356, 1.081356, 0.2058675]
      epsilon: [0.007738381, 0.007738381, 0.03990729]
      k: [1.002359, 1.002359, 0.1950604]
      b0: [2.41, 0.79, 0.92]
      beta1: [4.42753, 4.42753, 3.835331]
      beta2: [0.6534339, 0.6534339, 0.4903252]
      beta3: [0.1016531, 0.1016531, 0.06607611]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.02509302, 0.02509302, 0.08544575]
        delta_beta2_scale: [0.003703336, 0.003703336, 0.01092375]
        delta_beta3_scale: [0.0005761186, 0.0005761186, 0.001472082]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      observer_order: reduced
      acceleration_filter_s: 0.02
      c: [4.001349, 4.001349, 4.073703]
      epsilon: [0.1221443, 0.1221443, 0.05851002]
      k: [0.9795102, 0.9795102, 5.565279]
      b0: [7.21, 9.35, 1.27]
      beta1: [5.957002, 5.957002, 17.04056]
      beta2: [1.182862, 1.182862, 9.679351]
      beta3: [0.2475822, 0.2475822, 5.795454]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.01267382, 0.01267382, 0.09461495]
        delta_beta2_scale: [0.002516599, 0.002516599, 0.05374303]
        delta_beta3_scale: [0.0005267436, 0.0005267436, 0.03217833]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.09645602475988953, output_to_blade_pitch: 0.009236861382093987}
