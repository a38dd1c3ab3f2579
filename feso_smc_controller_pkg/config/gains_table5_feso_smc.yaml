# Gains of Table 5 of the paper, FESO_SMC column(s). Values from the paper except
# where marked. ROS 2 parameter file; also read by feso_smc_controller_pkg.core.load_gains().
# eso_smc: load this feso_smc file with controller_type:=eso_smc (tuner off).
attitude_controller:
  ros__parameters:
    controller_type: feso_smc
    gain_table: "Table 5"
    attitude:
      c: [108.0, 129.0, 95.0]
      epsilon: [0.65, 2.74, 0.45]
      k: [268.0, 96.0, 175.0]
      b0: [1.65, 0.52, 0.69]
      beta1: [79.0, 49.0, 127.0]
      beta2: [470.0, 71.0, 190.0]
      beta3: [52.0, 41.0, 55.0]
      zeta: [0.005, 0.01, 0.01]  # Table "xi" row = zeta of fal()
      lambda1: [0.5, 0.5, 0.5]    # not in the paper: Han's choice
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:                       # project choice, see docs/control.md
        e_scale: [0.005, 0.01, 0.01]        # = zeta
        de_scale: [0.5, 1.0, 1.0]   # = 100 zeta per s
        delta_beta1_scale: [0.79, 0.49, 1.27]  # 0.01 beta1 per step
        delta_beta2_scale: [4.7, 0.71, 1.9]  # 0.01 beta2 per step
        delta_beta3_scale: [0.52, 0.41, 0.55]  # 0.01 beta3 per step
        beta_lo_ratio: [0.7, 0.7, 0.7]  # keeps every corner of the beta box Hurwitz
        beta_hi_ratio: [1.5, 1.5, 1.5]
      u_min: [-40.756, -88.971, -130.89]  # = (blade-pitch limit - trim) / K: the plant's cyclic/tail limits
      u_max: [35.115, 88.971, 47.106]  # (ours; the paper gives none)
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]  # 0 = sgn(), as in the paper
      # K = b0 / b_real (quasi-steady, hover trim 30 kg, heli_sim_pkg.plant.control_effectiveness:
      # b_real roll 417.29, pitch 308.43, yaw 175.45 (rad/s^2)/rad); checked by
      # test/test_closed_loop_mapping.py. Trim = trim_hover at 30 kg (lat, lon, tail), rad.
      output_to_blade_pitch: [0.003954078, 0.001685945, 0.003932725]  # (lat, lon, tail) rad per unit of u
      trim_rad: [0.01115421, 0, 0.1647452]  # hover trim (lat, lon, tail)

# Attitude mode (paper sec. 3.1): no position/velocity loops; the position controller
# only passes the attitude reference through and holds the hover-trim collective.
position_controller:
  ros__parameters:
    controller_type: feso_smc
    gain_table: "Table 5"
    collective:
      trim_rad: 0.1186795  # hover trim collective at 30 kg, held in attitude mode
