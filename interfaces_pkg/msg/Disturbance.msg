# Disturbance applied by heli_sim from the next step on, published by the disturbance node on
# /heli/disturbance. Holds until the next Disturbance message.
std_msgs/Header header

geometry_msgs/Vector3 force       # external force on the centre of mass, body frame FRD, N
geometry_msgs/Vector3 moment      # external moment about the centre of mass, body frame FRD, N*m
geometry_msgs/Vector3 wind        # wind velocity (air mass velocity), ground frame NED, m/s

bool override_mass_properties     # false: mass and inertia below are ignored ("no override")
float64 mass                      # new mass, kg (used when override_mass_properties)
geometry_msgs/Vector3 inertia     # new principal inertias Ixx, Iyy, Izz, kg*m^2 (same)

builtin_interfaces/Time state_stamp  # header.stamp of the HeliState this disturbance answers (lockstep)
uint64 state_step                 # HeliState.step of that state
