# Gain set table5ap (feso_smc): table5 retargeted to the aircraft ardupilot_sitl_heli by
# scripts/retarget_gains.py (docs/plant.md, "The second airframe"). The gains are
# table5's; output_to_blade_pitch, trim_rad, the attitude u limits and the collective
# map are recomputed from ardupilot_sitl_heli's hover trim and quasi-steady b_real. Do not edit:
# regenerate.
attitude_controller:
  ros__parameters:
    controller_type: feso_smc
    gain_table: table5ap
    attitude:
      c: [108.0, 129.0, 95.0]
      epsilon: [0.65, 2.74, 0.45]
      k: [268.0, 96.0, 175.0]
      b0: [1.65, 0.52, 0.69]
      beta1: [79.0, 49.0, 127.0]
      beta2: [470.0, 71.0, 190.0]
      beta3: [52.0, 41.0, 55.0]
      zeta: [0.005, 0.01, 0.01]
      lambda1: [0.5, 0.5, 0.5]
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:
        e_scale: [0.005, 0.01, 0.01]
        de_scale: [0.5, 1.0, 1.0]
        delta_beta1_scale: [0.79, 0.49, 1.27]
        delta_beta2_scale: [4.7, 0.71, 1.9]
        delta_beta3_scale: [0.52, 0.41, 0.55]
        beta_lo_ratio: [0.7, 0.7, 0.7]
        beta_hi_ratio: [1.5, 1.5, 1.5]
      u_min: [-328.22697546353726, -178.25642973961016, -117.79943234920557]
      u_max: [324.5588736628997, 178.25642973961016, 50.73480763230613]
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]
      output_to_blade_pitch: [0.0004595687856920647, 0.0008414843729290101, 0.004153458668557738]
      trim_rad: [0.0008428725451569419, 0.0, 0.13927507344198878]
position_controller:
  ros__parameters:
    controller_type: feso_smc
    gain_table: table5ap
    collective: {trim_rad: 0.09645602475988953}
