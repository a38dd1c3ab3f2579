# Full state of the simulated helicopter, published by heli_sim on /heli/state.
# Frames (docs/conventions.md): ground = NED (x north, y east, z down), body = FRD.
# header.stamp: simulation time of this state; header.frame_id: "ned".
std_msgs/Header header

uint64 step                       # simulator step index (0 = initial trimmed state)

geometry_msgs/Vector3 position    # position of the centre of mass, ground frame NED, m
geometry_msgs/Vector3 velocity_body    # body-frame velocity u, v, w (FRD), m/s
geometry_msgs/Vector3 velocity_ground  # ground-frame velocity dX/dt, dY/dt, dZ/dt (NED), m/s
float64 roll                      # Euler roll phi (Z-Y-X), rad
float64 pitch                     # Euler pitch theta (Z-Y-X), rad
float64 yaw                       # Euler yaw psi (Z-Y-X), rad
geometry_msgs/Vector3 angular_velocity  # body rates p, q, r (FRD), rad/s

float64 flap_lon                  # longitudinal tip-path-plane tilt a1s, rad (positive tilts the disc aft)
float64 flap_lat                  # lateral tip-path-plane tilt b1s, rad (positive tilts the disc right)

float64 mass                      # mass the simulator uses now, kg (changes on a payload event)
geometry_msgs/Vector3 inertia     # principal moments of inertia Ixx, Iyy, Izz in use now, kg*m^2

RotorInputs applied_inputs        # rotor inputs (after saturation) held over the step that produced this state

# Ground-frame linear acceleration d(velocity_ground)/dt (NED), m/s^2 (issue 22 F). On /heli/state
# the plant's: the derivative of the ground velocity at this state, with the rotor inputs and the
# disturbance of the step that produced it (what an ideal accelerometer reads, plus gravity). On
# /heli/state_estimate with a realistic profile the flight computer's: the accelerometer sample
# rotated to NED by the estimated attitude, plus gravity, minus the estimator's acceleration-bias
# estimate (R*f_b + g - b). The velocity loop reads it with velocity.acceleration_source: measured.
geometry_msgs/Vector3 acceleration_ground
