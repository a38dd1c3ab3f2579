# ALIGN E1 PLUS agricultural helicopter: parameters of the 6-DOF plant (heli_sim_pkg.plant).
# Plain YAML, SI units. Every field: unit and origin.
#   [T4]  = Table 4 of the paper (seed 000_ac21645478f1a95b).
#   [G]   = Gavrilets, Mettler, Feron, "Nonlinear model for a small-size acrobatic helicopter",
#           AIAA 2001-4333 / "Dynamic model for a miniature aerobatic helicopter", MIT 2003
#           (the model structure; values marked [G] are X-Cell values or its typical choices).
#   [ours] = chosen by this project for a 30 kg, 0.923 m-radius helicopter (see docs/plant.md).
# Loaded and validated by heli_sim_pkg.plant.load_params(); unknown or missing fields are errors.

# --- environment ---
gravity_m_s2: 9.80665            # m/s^2, standard gravity [ours]
air_density_kg_m3: 1.225         # kg/m^3, ISA sea level [ours]

# --- mass properties (nominal; payload drop via set_mass_properties) ---
mass_kg: 30.0                    # kg, [T4] initial value ("modify": 15)
inertia_xx_kg_m2: 0.51           # kg m^2, [T4] Ix ("modify": 0.42)
inertia_yy_kg_m2: 0.69           # kg m^2, [T4] Iy ("modify": 0.57)
inertia_zz_kg_m2: 1.26           # kg m^2, [T4] Iz ("modify": 0.91)

# --- main rotor ---
main_rotor_radius_m: 0.923       # m, [T4]
main_rotor_speed_rad_s: 195.0    # rad/s, [T4] (tip speed 180 m/s)
main_rotor_blades: 2             # -, [ours] two-bladed (ALIGN class)
main_rotor_chord_m: 0.075        # m, [ours] -> solidity 0.052, C_T/sigma ~ 0.05 at hover
main_rotor_lift_slope_per_rad: 5.5   # 1/rad, [G] (X-Cell a = 5.5)
main_rotor_profile_drag_coeff: 0.024 # -, [G] C_D0 (X-Cell 0.024)
main_rotor_hub_stiffness_nm_rad: 120.0  # N m/rad, [ours] K_beta (X-Cell 54 at 8 kg, scaled up)
main_rotor_hub_height_m: 0.30    # m, [ours] h_mr: hub above CG
main_rotor_lock_number: 3.5      # -, [ours] gamma; gives tau = 16/(gamma*Omega) = 0.0234 s
# Flapping (tip-path-plane) time constant, s. null -> derived from the Lock number,
# tau = 16/(gamma*Omega). 0.005 s is the value for the paper scenarios: the paper's attitude
# gains (c ~ 100, k ~ 200) need a moment that follows the cyclic almost at once (paper-notes:
# tau >= 0.02 s went unstable in a one-axis sketch). Realistic small helicopters: 0.035-0.07 s.
flapping_time_constant_s: 0.005
lon_cyclic_to_flap_rad_rad: 1.0  # rad/rad, [ours] A_lon: steady a1s per rad of lon. cyclic (flybarless)
lat_cyclic_to_flap_rad_rad: 1.0  # rad/rad, [ours] B_lat: steady b1s per rad of lat. cyclic
flap_speed_derivative_scale: 1.0 # -, [G] K_mu scales da1s/dmu = 2*K_mu*(4/3 th0 - lambda0) (X-Cell 0.2, flybar)
induced_inflow_iterations: 4     # -, [ours] fixed Newton iterations of the inflow (bit-reproducible)

# --- tail rotor ---
tail_rotor_radius_m: 0.157       # m, [T4]
tail_rotor_speed_rad_s: 1146.0   # rad/s, [T4] (tip speed 180 m/s)
tail_rotor_blades: 2             # -, [ours]
tail_rotor_chord_m: 0.032        # m, [ours]
tail_rotor_lift_slope_per_rad: 5.0   # 1/rad, [G] (X-Cell tail a = 5.0)
tail_rotor_arm_m: 1.10           # m, [ours] l_tr: tail rotor hub behind CG (R_main + R_tail + gap)
tail_rotor_height_m: 0.10        # m, [ours] h_tr: tail rotor hub above CG

# --- fuselage (equivalent flat-plate areas, drag = 0.5 rho S V v) ---
fuselage_area_x_m2: 0.25         # m^2, [ours] frontal (X-Cell 0.1 at 8 kg, scaled by mass^(2/3))
fuselage_area_y_m2: 0.65         # m^2, [ours] side
fuselage_area_z_m2: 0.55         # m^2, [ours] vertical (sits in the rotor downwash)

# --- input limits (blade pitch, rad); inputs are clipped to [min, max] ---
collective_min_rad: -0.10        # rad, [ours] about -6 deg
collective_max_rad: 0.30         # rad, [ours] about 17 deg (hover ~ 0.11)
lon_cyclic_max_rad: 0.15         # rad, [ours] +-8.6 deg symmetric
lat_cyclic_max_rad: 0.15         # rad, [ours] +-8.6 deg symmetric
tail_collective_min_rad: -0.35   # rad, [ours] about -20 deg
tail_collective_max_rad: 0.35    # rad, [ours] about +20 deg (hover ~ 0.15)

# --- landing gear ---
skid_height_m: 0.40             # m, [ours] skids below the CG (30 kg spraying helicopter, tank between the skids); the ground test of docs/plant.md
