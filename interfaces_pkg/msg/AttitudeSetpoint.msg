# Attitude and collective setpoint, from position_controller to attitude_controller on
# /heli/attitude_setpoint. Euler angles Z-Y-X, NED/FRD (docs/conventions.md).
# Derivatives are 0 where the producer does not know them.
std_msgs/Header header

float64 roll                      # roll target phi_g, rad
float64 pitch                     # pitch target theta_g, rad
float64 yaw                       # yaw target psi_g, rad
geometry_msgs/Vector3 rate        # first derivatives of (roll, pitch, yaw) targets, rad/s
geometry_msgs/Vector3 acceleration  # second derivatives of (roll, pitch, yaw) targets, rad/s^2
float64 collective                # main rotor collective to apply, rad of blade pitch

builtin_interfaces/Time state_stamp  # header.stamp of the HeliState this setpoint answers (lockstep)
uint64 state_step                 # HeliState.step of that state
