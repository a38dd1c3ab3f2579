# Gain set track6rap (eso_smc): track6r retargeted to the aircraft ardupilot_sitl_heli by
# scripts/retarget_gains.py (docs/plant.md, "The second airframe"). The gains are
# track6r's; output_to_blade_pitch, trim_rad, the attitude u limits and the collective
# map are recomputed from ardupilot_sitl_heli's hover trim and quasi-steady b_real. Do not edit:
# regenerate.
attitude_controller:
  ros__parameters:
    controller_type: eso_smc
    gain_table: track6rap
    attitude:
      c: [2.584137, 2.584137, 2.584137]
      epsilon: [2.3971, 2.3971, 2.3971]
      k: [6.059229, 6.059229, 6.059229]
      b0: [1.15, 0.32, 0.65]
      beta1: [95.94303, 95.94303, 95.94303]
      beta2: [216.9655, 306.8354, 306.8354]
      beta3: [615.0407, 1034.371, 1034.371]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.9594303, 0.9594303, 0.9594303]
        delta_beta2_scale: [2.169655, 3.068354, 3.068354]
        delta_beta3_scale: [6.150407, 10.34371, 10.34371]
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
    controller_type: eso_smc
    gain_table: track6rap
    position:
      c: [0.3909118, 0.3909118, 0.8638099]
      epsilon: [0.02146014, 0.02146014, 0.003241282]
      k: [4.822364, 4.822364, 5.327215]
      b0: [2.41, 0.79, 0.92]
      beta1: [9.851772, 9.851772, 11.17942]
      beta2: [3.235247, 3.235247, 4.165981]
      beta3: [1.1199, 1.1199, 1.636417]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.09851772, 0.09851772, 0.1117942]
        delta_beta2_scale: [0.03235247, 0.03235247, 0.04165981]
        delta_beta3_scale: [0.011199, 0.011199, 0.01636417]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [1.14339, 1.14339, 0.7174026]
      epsilon: [0.04891562, 0.04891562, 0.01042376]
      k: [12.48045, 12.48045, 28.78037]
      b0: [7.21, 9.35, 1.27]
      beta1: [5.346923, 5.346923, 34.46707]
      beta2: [0.9529861, 0.9529861, 39.59928]
      beta3: [0.1790392, 0.1790392, 47.9567]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.05346923, 0.05346923, 0.3446707]
        delta_beta2_scale: [0.009529861, 0.009529861, 0.3959928]
        delta_beta3_scale: [0.001790392, 0.001790392, 0.479567]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.09645602475988953, output_to_blade_pitch: 0.009236861382093987}
