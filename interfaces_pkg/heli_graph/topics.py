"""heli_graph.topics: the graph's topic names (docs/graph.md, "Topics") and the JSON status message.

No rclpy: names and a std_msgs/String builder that takes the message class.
"""
import json

TOPIC_STATE = '/heli/state'
TOPIC_STATE_ESTIMATE = '/heli/state_estimate'
TOPIC_IMU = '/heli/imu'
TOPIC_GNSS = '/heli/gnss'
TOPIC_ODOM = '/heli/odom'
TOPIC_CLOCK = '/clock'
TOPIC_ROTOR_CMD = '/heli/rotor_cmd'
TOPIC_DISTURBANCE = '/heli/disturbance'
TOPIC_REFERENCE = '/heli/reference'
TOPIC_ATTITUDE_SETPOINT = '/heli/attitude_setpoint'
TOPIC_OBSERVER_POSITION = '/heli/observer/position'
TOPIC_OBSERVER_ATTITUDE = '/heli/observer/attitude'
TOPIC_SIM_STATUS = '/heli/sim_status'
TOPIC_RUN_INFO = '/heli/run_info'


def status_message(msg_type, data):
    """A std_msgs/String carrying ``data`` as JSON."""
    msg = msg_type()
    msg.data = json.dumps(data, sort_keys=True)
    return msg
