# State of one control loop, on /heli/observer/position and /heli/observer/attitude.
std_msgs/Header header

string controller_type            # "smc", "eso_smc" or "feso_smc"
ObserverChannel[] channels        # one entry per channel of the loop
uint32 fault_count                # steps rejected so far for non-finite input (output held)

builtin_interfaces/Time state_stamp  # header.stamp of the HeliState this answers (lockstep)
uint64 state_step                 # HeliState.step of that state
