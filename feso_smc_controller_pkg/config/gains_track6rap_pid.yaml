# Gain set track6rap (pid): track6r retargeted to the aircraft ardupilot_sitl_heli by
# scripts/retarget_gains.py (docs/plant.md, "The second airframe"). The file was made
# for align_e1_plus; its values in blade-pitch units (rate_p, rate_i, rate_d, rate_ff,
# rate_imax, i_leak_min per axis; collective per_accel) are multiplied by b_real of
# align_e1_plus / b_real of ardupilot_sitl_heli of their channel (quasi-steady, at the hover
# trim), its trims are ardupilot_sitl_heli's; angle_p, rate_max and the outer loops are
# track6r's. Do not edit: regenerate.
attitude_controller:
  ros__parameters:
    controller_type: pid
    gain_table: track6rap
    attitude:
      angle_p: [7.502411, 7.502411, 7.502411]
      rate_max: [2.0, 2.0, 2.0]
      rate_p: [0.004640078485554266, 0.026797187831839066, 0.10032000098997915]
      rate_i: [0.03363417103975975, 0.1942426359313732, 0.7271816095862952]
      rate_d: [0.0, 0.0, 0.0]
      rate_ff: [0.0, 0.0, 0.0]
      rate_imax: [0.005811327043622873, 0.024955859656462437, 0.1056127523922932]
      i_leak_min: [0.0, 0.0, 0.0]
      i_leak_per_s: [0.0, 0.0, 0.0]
      filt_t_hz: [0.0, 0.0, 0.0]
      filt_e_hz: [0.0, 0.0, 0.0]
      filt_d_hz: [20.0, 20.0, 20.0]
      trim_rad: [0.0008428725451569419, 0.0, 0.13927507344198878]
position_controller:
  ros__parameters:
    controller_type: pid
    gain_table: track6rap
    position:
      pos_p: [0.9228792, 0.9228792, 3.874911]
      vel_ff: [1.0, 1.0, 1.0]
    velocity:
      vel_p: [3.976237, 3.976237, 7.806701]
      vel_i: [1.144023, 1.144023, 0.5197003]
      vel_d: [0.0, 0.0, 0.0]
      vel_imax: [2.0, 2.0, 4.0]
      filt_e_hz: [0.0, 0.0, 0.0]
      filt_d_hz: [5.0, 5.0, 5.0]
      accel_ff: [1.0, 1.0, 1.0]
    collective: {trim_rad: 0.09645602475988953, per_accel: 0.007269111506073698}
