# Aircraft profile "realistic_ap": the realistic profile of the second airframe
# (plant.aircraft: ardupilot_sitl_heli, a 4.54 kg 600-size helicopter; docs/plant.md, "The second
# airframe", and docs/aircraft.md for the format). Loaded and validated by
# heli_sim_pkg.aircraft.profile.load_profile('realistic_ap').
# What differs from profile_realistic.yaml (the 30 kg ALIGN's) and why:
#   - rotor: the airframe's own identified lag, ArduPilot SITL's 600-size tf = 0.068232 s
#     (SIM_Helicopter.cpp, the source of config/ardupilot_sitl_heli.yaml), not the 0.05 s middle of
#     the 0.035-0.07 s band the ALIGN profile takes.
#   - servos: the same figures. They are hobby-helicopter digital servos' (0.05-0.1 s per 60 deg,
#     ../shared/notes/realism-figures.md), the servo class a 600-size helicopter flies; the
#     aircraft file's blade-pitch spans are the ALIGN's (-0.10..0.30 rad collective, +-0.15 rad
#     cyclic, +-0.35 rad tail), so the same linkage ratios give the same arm travel.
#   - sensors and timing: the same (ADIS16448-class IMU at 200 Hz, RTK GNSS, altimeter, 5 ms
#     command delay): the mission (spraying at 2-5 m) needs RTK on either airframe; a 600-size
#     with stand-alone GNSS (1-2.5 m CEP) would be a different comparison, dominated by the fix.
# Tags: [src] a public figure (source named on the line), [ours] chosen by this project.
name: realistic_ap
description: "4.54 kg 600-size helicopter as flown: its 0.068 s rotor lag, 5 ms delay, digital servos, ADIS16448-class IMU, RTK GNSS, altimeter, estimator"

rotor:
  # Tip-path-plane flapping lag, s. [src] ArduPilot SITL's 600-size helicopter: tf = 0.068232 s
  # (the aircraft file's own value, restated so that the profile does not override it).
  # Overridden by a scenario's plant.flapping_time_constant_s.
  flapping_time_constant_s: 0.068232

timing:
  # State -> command at the servos, s. [src] flight stacks run attitude loops at 200-400 Hz and a
  # command reaches the servos one control period or more after its measurement (PX4);
  # one period of this testbed's 200 Hz state/attitude rate = 0.005 s = 1 state step.
  command_delay_s: 0.005

servos:
  # Blade pitch rate limit = (pi/3) / speed_s_per_60deg * blade_pitch_per_servo_arm;
  # first-order lag tau = 1 / (2 pi bandwidth_hz).
  swashplate:                      # the three swashplate servos (collective, lon, lat)
    # [src] helicopter digital servos: 0.05-0.1 s per 60 deg at no load (datasheet speed).
    speed_s_per_60deg: 0.08
    # [src] a swashplate linkage maps ~3 deg of blade pitch per 10 deg of servo arm ("a few
    # degrees of cyclic per 10 deg of arm"): 0.30 rad/rad. The aircraft file's collective span
    # (-0.10..0.30 rad) then needs +-38 deg of arm, its cyclic (+-0.15 rad) +-29 deg.
    # -> rate limit (pi/3)/0.08*0.30 = 3.93 rad/s of blade pitch (225 deg/s).
    blade_pitch_per_servo_arm: 0.30
    # [ours] position-loop bandwidth of a digital servo under swashplate load: 12 Hz
    # -> tau = 1/(2 pi 12) = 0.0133 s (docs/aircraft.md: why).
    bandwidth_hz: 12.0
    # [ours] 1 us of pulse-width dead band (digital-servo datasheets: 1-2 us); with the standard
    # PWM convention (1000-2000 us over ~90 deg of arm, 0.09 deg/us) 1 us = 1.57e-3 rad of arm
    # = 4.7e-4 rad of blade pitch.
    deadband_rad: 0.00047
    # [src] flight controllers output the servo pulse in whole microseconds (PX4 PWM_*, ArduPilot
    # SERVOn_* parameters are in us): 1 us = 4.7e-4 rad of blade pitch, as above.
    resolution_rad: 0.00047
  tail:
    # [src] tail (gyro) servos are the fastest helicopter servos: ~0.04 s per 60 deg.
    speed_s_per_60deg: 0.04
    # [ours] +-0.35 rad of tail pitch (aircraft file) at +-40 deg (0.70 rad) of arm: 0.50 rad/rad.
    # -> rate limit (pi/3)/0.04*0.50 = 13.1 rad/s of tail pitch (750 deg/s).
    blade_pitch_per_servo_arm: 0.50
    # [ours] lighter load, faster loop: 20 Hz -> tau = 0.0080 s.
    bandwidth_hz: 20.0
    # [ours] 1 us of dead band and [src] 1 us output resolution, at 0.09 deg/us and 0.50 rad/rad:
    # 1.57e-3 * 0.50 = 7.9e-4 rad (a 760 us narrow-band tail servo would double both).
    deadband_rad: 0.00079
    resolution_rad: 0.00079

sensors:
  imu:
    # Must equal the run's state rate (checked when the run is built). [src] flight stacks sample
    # the IMU at >= 200 Hz (issue 10: "IMU at >= 200 Hz"); the testbed's state rate is 200 Hz.
    rate_hz: 200.0
    # [src] ADIS16448 defaults of the RotorS / PX4 Gazebo-classic IMU plugin
    # (ethz-asl/rotors_simulator, rotors_gazebo_plugins/include/rotors_gazebo_plugins/
    # gazebo_imu_plugin.h; the same numbers in gz-sensors' IMU test and the Pegasus simulator).
    gyro:
      noise_density_rad_s_sqrt_hz: 3.3937e-4        # 2 * 35 / 3600 * pi/180 (sigma at 200 Hz: 4.8e-3 rad/s)
      bias_random_walk_rad_s2_sqrt_hz: 3.8785e-5    # 2 * 4 / 3600 * pi/180
      bias_correlation_time_s: 1000.0               # kDefaultAdisGyroscopeBiasCorrelationTime
      turn_on_bias_sigma_rad_s: 8.7266e-3           # 0.5 deg/s
    accel:
      noise_density_m_s2_sqrt_hz: 4.0e-3            # 2 * 2e-3
      bias_random_walk_m_s3_sqrt_hz: 6.0e-3         # 2 * 3e-3
      bias_correlation_time_s: 300.0                # kDefaultAdisAccelerometerBiasCorrelationTime
      # [ours] what is left after the flight controller's accelerometer calibration and level
      # trim (ArduPilot INS_ACCOFFS / AHRS_TRIM, PX4 sensor calibration), not the raw part's
      # 20 mg (RotorS: 20e-3 * 9.8 = 0.196): on a rotorcraft the rotor's specific force points
      # along body -z, so an accelerometer bias is indistinguishable from tilt and no estimator
      # removes it (docs/sensors.md): the raw 20 mg would be ~1 deg of unobservable tilt error.
      # 3 mg -> 0.17 deg, the residual a level calibration leaves.
      turn_on_bias_sigma_m_s2: 0.0294               # 3e-3 * 9.80665 (3 mg, calibrated)
  gnss:
    # [src] RTK GNSS as flown on spraying aircraft: ~1 cm + 1 ppm horizontal, about twice that
    # vertical, 5-20 Hz, latency tens of ms to ~0.1 s (ArduPilot SIM_GPS1_LAG_MS / GPS_DELAY_MS,
    # PX4 EKF2_GPS_DELAY model and compensate it).
    rate_hz: 10.0                  # Hz (middle of 5-20 Hz); 200/10 = 20 state steps per fix
    latency_s: 0.05                # s = 10 state steps
    horizontal_sigma_m: 0.01       # m, per horizontal axis (RTK fixed)
    vertical_sigma_m: 0.02         # m (about twice the horizontal)
    velocity_sigma_m_s: 0.03       # m/s, per horizontal axis (Doppler velocity of RTK receivers)
    vertical_velocity_sigma_m_s: 0.05   # m/s
    heading_sigma_rad: 0.00524     # rad = 0.3 deg, dual-antenna (moving-baseline RTK) heading
  altimeter:
    # [ours] a radar/laser altimeter of the kind agricultural aircraft use for terrain following:
    # 50 Hz (4 state steps), 20 ms latency (4 steps), 5 cm 1-sigma.
    rate_hz: 50.0
    latency_s: 0.02
    sigma_m: 0.05

# Flight-controller estimator (attitude filter + position/velocity Kalman filter with delayed
# fusion): fields and defaults in heli_sim_pkg/aircraft/estimator.py and docs/sensors.md.
estimator:
  # [ours] a run starts in trimmed flight with the estimator aligned on the true attitude and
  # position; its gyro-bias estimate starts converged too (the gyro's turn-on bias: what the
  # boot-time gyro calibration, ArduPilot INS_GYR_CAL / PX4's, and a few time constants of the
  # bias loop leave), not at 0: from 0, the 0.5 deg/s turn-on bias took the bias loop's 4 s to
  # settle and put 1-2 deg of attitude error into the first 8 s of every run, the same for every
  # law (eighth session, docs/sensors.md "The estimator's start").
  initial_gyro_bias: converged
