# 600-size single-rotor helicopter matched to ArduPilot SITL's conventional helicopter model
# (ArduPilot/ardupilot, libraries/SITL/SIM_Helicopter.cpp and SIM_Helicopter.h, read at commits
# 01756036261c and 062dade1895d): the validation case of heli_sim_pkg.plant.validation
# (scripts/validate_plant.py, docs/plant.md "Validation against published models").
# Plain YAML, SI units; the same fields as config/align_e1_plus.yaml. Every field: its origin.
#   [AP]   = a number of the ArduPilot SITL model (its source, cited above).
#   [AP-fit] = chosen so that this plant's hover derivative equals ArduPilot's (a fitted value:
#              the comparison of that derivative only checks the fit).
#   [G]    = Gavrilets, Mettler, Feron X-Cell 60 value or form (AIAA 2001-4333).
#   [ours] = chosen here for a 600-size (4.5 kg, 1.35 m rotor) helicopter; ArduPilot's model is a
#            stability-derivative model and gives no rotor geometry.

# --- environment ---
gravity_m_s2: 9.80665            # m/s^2, standard gravity (ArduPilot GRAVITY_MSS)
air_density_kg_m3: 1.225         # kg/m^3, ISA sea level

# --- mass properties ---
mass_kg: 4.54                    # kg, [AP] mass = 4.54 (10 lb)
inertia_xx_kg_m2: 0.10           # kg m^2, [ours] 600 class (X-Cell 0.18 at 8.2 kg)
inertia_yy_kg_m2: 0.581          # kg m^2, [AP-fit] (K_beta + T h_mr)/Iyy = Ma1s = 617.5 1/s^2
inertia_zz_kg_m2: 0.20           # kg m^2, [AP] izz = 0.2

# --- main rotor ---
main_rotor_radius_m: 0.675       # m, [ours] 600-size (600 mm blades + hub)
main_rotor_speed_rad_s: 157.08   # rad/s, [AP] nominal_rpm = 1500
main_rotor_blades: 2             # -, [ours]
main_rotor_chord_m: 0.058        # m, [G] X-Cell c_mr = 0.058 (600-size blades 0.05-0.06)
main_rotor_lift_slope_per_rad: 5.5   # 1/rad, [G]
main_rotor_profile_drag_coeff: 0.024 # -, [G]
main_rotor_hub_stiffness_nm_rad: 350.0  # N m/rad, [AP-fit] (K_beta + T h_mr)/Ixx = Lb1s = 3588.6 1/s^2
main_rotor_hub_height_m: 0.20    # m, [ours]
main_rotor_lock_number: 3.5      # -, [ours] (unused: the time constant below is given)
flapping_time_constant_s: 0.068232   # s, [AP] tf_inv = 1/0.068232
lon_cyclic_to_flap_rad_rad: 1.0  # rad/rad, [ours] flybarless; the comparison is per rad of steady TPP tilt
lat_cyclic_to_flap_rad_rad: 1.0  # rad/rad, [ours] likewise
flap_speed_derivative_scale: 1.0 # -, [G] form (flybarless)
induced_inflow_iterations: 4     # -, as the ALIGN file

# --- tail rotor ---
tail_rotor_radius_m: 0.13        # m, [G] X-Cell r_tr = 0.13 (600-size tail blades ~ 0.1 m + hub)
tail_rotor_speed_rad_s: 732.0    # rad/s, [G] X-Cell gear ratio 4.66 x 157.08
tail_rotor_blades: 2             # -, [ours]
tail_rotor_chord_m: 0.029        # m, [G] X-Cell c_tr = 0.029
tail_rotor_lift_slope_per_rad: 5.0   # 1/rad, [G]
tail_rotor_arm_m: 0.85           # m, [AP] tr_dist = 0.85
tail_rotor_height_m: 0.08        # m, [G] X-Cell h_tr = 0.08

# --- fuselage (X-Cell 0.1 / 0.22 / 0.15 m^2 at 8.2 kg, scaled by mass^(2/3): x 0.674) ---
fuselage_area_x_m2: 0.067        # m^2, [G] scaled
fuselage_area_y_m2: 0.148        # m^2, [G] scaled
fuselage_area_z_m2: 0.101        # m^2, [G] scaled

# --- input limits (blade pitch, rad) ---
collective_min_rad: -0.10        # rad, [ours]
collective_max_rad: 0.30         # rad, [ours]
lon_cyclic_max_rad: 0.15         # rad, [ours]
lat_cyclic_max_rad: 0.15         # rad, [ours]
tail_collective_min_rad: -0.35   # rad, [ours]
tail_collective_max_rad: 0.35    # rad, [ours]

# --- landing gear ---
skid_height_m: 0.10             # m, [AP] frame_height = 0.1

# --- payload events (heli_sim_pkg.aircraft.payload; docs/plant.md "The second airframe") ---
# Scenario and campaign payload events are written for the 30 kg ALIGN (30 -> 15 kg, Table 4):
# on this aircraft each mass and flow rate is the same fraction of its nominal (maximum
# take-off) mass 4.54 kg as of the ALIGN's 30 kg (x 0.15133), each principal inertia the same
# fraction of its own (x 0.196 / 0.842 / 0.159). [ours]: the rule keeps the relative change of
# every plant gain that the payload scenarios test.
payload:
  reference_aircraft: align_e1_plus

# --- disturbance loads (heli_sim_pkg.aircraft.payload; docs/plant.md "The second airframe") ---
# Scenario and campaign pulses (force_n, moment_nm) are written for the ALIGN too: on this
# aircraft each force is scaled by the mass ratio 4.54/30 (x 0.15133) and each moment, axis by
# axis, by the inertia ratio (x 0.196 / 0.842 / 0.159), so a pulse gives it the ALIGN's linear and
# angular accelerations (10 N m about x, y, z: 1.96 / 8.42 / 1.59 N m). Winds are not scaled
# (air velocities). [ours]
disturbance_loads:
  reference_aircraft: align_e1_plus
