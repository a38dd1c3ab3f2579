# Reference of the trajectory node on /heli/reference. Ground frame NED (z down), m.
std_msgs/Header header

geometry_msgs/Vector3 position      # reference position, NED, m
geometry_msgs/Vector3 velocity      # its first derivative, NED, m/s
geometry_msgs/Vector3 acceleration  # its second derivative, NED, m/s^2
float64 yaw                         # reference yaw psi, rad
float64 yaw_rate                    # its derivative, rad/s
float64 yaw_acceleration            # its second derivative, rad/s^2

# Attitude-only scenarios (paper sec. 3.1) drive the attitude loop directly:
bool attitude_mode                  # true: the fields below are the reference, position fields unused
geometry_msgs/Vector3 attitude      # roll, pitch, yaw targets, rad
geometry_msgs/Vector3 attitude_rate # their first derivatives, rad/s
geometry_msgs/Vector3 attitude_acceleration  # their second derivatives, rad/s^2

builtin_interfaces/Time state_stamp # header.stamp of the HeliState this reference answers (lockstep)
uint64 state_step                   # HeliState.step of that state
