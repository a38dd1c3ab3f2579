# Gains of Table 6 of the paper, FESO_SMC column(s). Values from the paper except
# where marked. ROS 2 parameter file; also read by feso_smc_controller_pkg.core.load_gains().
# eso_smc: load this feso_smc file with controller_type:=eso_smc (tuner off).
attitude_controller:
  ros__parameters:
    controller_type: feso_smc
    gain_table: "Table 6"
    attitude:
      c: [52.0, 78.0, 65.0]
      epsilon: [0.35, 1.24, 0.71]
      k: [124.0, 128.0, 165.0]
      b0: [1.15, 0.32, 0.65]
      beta1: [74.0, 65.0, 145.0]
      beta2: [505.0, 61.0, 208.0]
      beta3: [64.0, 32.0, 51.0]
      zeta: [0.005, 0.01, 0.01]  # Table "xi" row = zeta of fal()
      lambda1: [0.5, 0.5, 0.5]    # not in the paper: Han's choice
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:                       # project choice, see docs/control.md
        e_scale: [0.005, 0.01, 0.01]        # = zeta
        de_scale: [0.5, 1.0, 1.0]   # = 100 zeta per s
        delta_beta1_scale: [0.74, 0.65, 1.45]  # 0.01 beta1 per step
        delta_beta2_scale: [5.05, 0.61, 2.08]  # 0.01 beta2 per step
        delta_beta3_scale: [0.64, 0.32, 0.51]  # 0.01 beta3 per step
        beta_lo_ratio: [0.7, 0.7, 0.7]  # keeps every corner of the beta box Hurwitz
        beta_hi_ratio: [1.5, 1.5, 1.5]
      u_min: [-58.477, -144.58, -138.94]  # = (blade-pitch limit - trim) / K: the plant's cyclic/tail limits
      u_max: [50.382, 144.58, 50.005]  # (ours; the paper gives none)
      u_rate_max: [100000.0, 100000.0, 100000.0]
      boundary_layer: [0.0, 0.0, 0.0]  # 0 = sgn(), as in the paper
      # K = b0 / b_real (quasi-steady, hover trim 30 kg, heli_sim_pkg.plant.control_effectiveness:
      # b_real roll 417.29, pitch 308.43, yaw 175.45 (rad/s^2)/rad); checked by
      # test/test_closed_loop_mapping.py. Trim = trim_hover at 30 kg (lat, lon, tail), rad.
      output_to_blade_pitch: [0.002755872, 0.001037505, 0.003704741]  # (lat, lon, tail) rad per unit of u
      trim_rad: [0.01115421, 0, 0.1647452]  # hover trim (lat, lon, tail)

position_controller:
  ros__parameters:
    controller_type: feso_smc
    gain_table: "Table 6"
    position:
      c: [87.0, 85.0, 91.0]
      epsilon: [1.25, 5.01, 2.32]
      k: [41.0, 65.0, 86.0]
      b0: [2.41, 0.79, 0.92]
      beta1: [30.0, 45.0, 96.0]
      beta2: [212.0, 79.0, 180.0]
      beta3: [101.0, 97.0, 82.0]
      zeta: [0.01, 0.01, 0.01]  # Table "xi" row = zeta of fal()
      lambda1: [0.5, 0.5, 0.5]    # not in the paper: Han's choice
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:                       # project choice, see docs/control.md
        e_scale: [0.01, 0.01, 0.01]        # = zeta
        de_scale: [1.0, 1.0, 1.0]   # = 100 zeta per s
        delta_beta1_scale: [0.3, 0.45, 0.96]  # 0.01 beta1 per step
        delta_beta2_scale: [2.12, 0.79, 1.8]  # 0.01 beta2 per step
        delta_beta3_scale: [1.01, 0.97, 0.82]  # 0.01 beta3 per step
        beta_lo_ratio: [0.7, 0.7, 0.7]  # keeps every corner of the beta box Hurwitz
        beta_hi_ratio: [1.5, 1.5, 1.5]
      u_min: [-8.0, -8.0, -3.0]
      u_max: [8.0, 8.0, 3.0]
      u_rate_max: [1000.0, 1000.0, 1000.0]
      boundary_layer: [0.0, 0.0, 0.0]  # 0 = sgn(), as in the paper
    velocity:
      c: [45.0, 46.0, 95.0]
      epsilon: [1.15, 1.12, 0.52]
      k: [101.0, 105.0, 56.0]
      b0: [7.21, 9.35, 1.27]
      beta1: [412.0, 105.0, 27.0]
      beta2: [124.0, 112.0, 53.0]
      beta3: [42.0, 45.0, 72.0]
      zeta: [0.01, 0.01, 0.01]  # Table "xi" row = zeta of fal()
      lambda1: [0.5, 0.5, 0.5]    # not in the paper: Han's choice
      lambda2: [0.25, 0.25, 0.25]
      fuzzy:                       # project choice, see docs/control.md
        e_scale: [0.01, 0.01, 0.01]        # = zeta
        de_scale: [1.0, 1.0, 1.0]   # = 100 zeta per s
        delta_beta1_scale: [4.12, 1.05, 0.27]  # 0.01 beta1 per step
        delta_beta2_scale: [1.24, 1.12, 0.53]  # 0.01 beta2 per step
        delta_beta3_scale: [0.42, 0.45, 0.72]  # 0.01 beta3 per step
        beta_lo_ratio: [0.7, 0.7, 0.7]  # keeps every corner of the beta box Hurwitz
        beta_hi_ratio: [1.5, 1.5, 1.5]
      u_min: [-0.35, -0.35, -20.0]
      u_max: [0.35, 0.35, 20.0]
      u_rate_max: [2.0, 2.0, 200.0]
      boundary_layer: [0.0, 0.0, 0.0]  # 0 = sgn(), as in the paper
    collective:
      trim_rad: 0.1186795  # hover trim collective at 30 kg
      output_to_blade_pitch: 0.01169044  # = b0_vz / b_real,vertical (108.64 (m/s^2)/rad), rad per unit of u_z
