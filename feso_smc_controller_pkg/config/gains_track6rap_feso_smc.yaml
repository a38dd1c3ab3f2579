# Gain set track6rap (feso_smc): track6r retargeted to the aircraft ardupilot_sitl_heli by
# scripts/retarget_gains.py (docs/plant.md, "The second airframe"). The gains are
# track6r's; output_to_blade_pitch, trim_rad, the attitude u limits and the collective
# map are recomputed from ardupilot_sitl_heli's hover trim and quasi-steady b_real. Do not edit:
# regenerate.
attitude_controller:
  ros__parameters:
    controller_type: feso_smc
    gain_table: track6rap
    attitude:
      c: [19.08691, 19.08691, 19.08691]
      epsilon: [0.434653, 0.434653, 0.434653]
      k: [3.825692, 3.825692, 3.825692]
      b0: [1.15, 0.32, 0.65]
      beta1: [72.37789, 72.37789, 72.37789]
      beta2: [123.4741, 174.6187, 174.6187]
      beta3: [264.0473, 444.0729, 444.0729]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [1.158119, 1.158119, 1.158119]
        delta_beta2_scale: [1.975711, 2.794077, 2.794077]
        delta_beta3_scale: [4.225026, 7.105618, 7.105618]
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
    gain_table: track6rap
    position:
      c: [0.2705863, 0.2705863, 1.0886]
      epsilon: [0.03553345, 0.03553345, 0.03358373]
      k: [0.835541, 0.835541, 0.3136894]
      b0: [2.41, 0.79, 0.92]
      beta1: [5.241866, 5.241866, 7.539955]
      beta2: [0.9159053, 0.9159053, 1.895031]
      beta3: [0.1686918, 0.1686918, 0.502045]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.04071495, 0.04071495, 0.03690558]
        delta_beta2_scale: [0.007114079, 0.007114079, 0.009275542]
        delta_beta3_scale: [0.001310274, 0.001310274, 0.002457343]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: velocity_rate
      command_limit: [8.0, 8.0, 3.0]
      u_min: [-1.244813, -3.797468, -2.173913]
      u_max: [1.244813, 3.797468, 2.173913]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    velocity:
      c: [0.4794039, 0.4794039, 0.319391]
      epsilon: [0.03048582, 0.03048582, 0.0205376]
      k: [4.344095, 4.344095, 4.103536]
      b0: [7.21, 9.35, 1.27]
      beta1: [8.086285, 8.086285, 29.49682]
      beta2: [2.1796, 2.1796, 29.00208]
      beta3: [0.619275, 0.619275, 30.05813]
      zeta: [0.01, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.01, 0.01, 0.01]
        de_scale: [1.0, 1.0, 1.0]
        delta_beta1_scale: [0.04855997, 0.04855997, 0.1035367]
        delta_beta2_scale: [0.01308899, 0.01308899, 0.1018001]
        delta_beta3_scale: [0.003718887, 0.003718887, 0.105507]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      output: tilt_rate
      command_limit: [0.35, 0.35, 0.2]
      u_min: [-1.360146, -1.04884, -42.76999]
      u_max: [1.360146, 1.04884, 42.76999]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
    collective: {trim_rad: 0.09645602475988953, output_to_blade_pitch: 0.009236861382093987}
