# Rotor command from attitude_controller to heli_sim on /heli/rotor_cmd.
# header.stamp: the time the command was computed (sim time).
std_msgs/Header header

RotorInputs inputs                # commanded blade pitch, rad (see RotorInputs.msg for signs)

builtin_interfaces/Time state_stamp  # header.stamp of the HeliState this command answers (lockstep matching)
uint64 state_step                 # HeliState.step of that state
