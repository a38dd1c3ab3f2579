"""heli_graph: what every node of the graph shares (docs/graph.md), one module per concern.

| module | concern |
| --- | --- |
| :mod:`.topics` | topic names, the JSON status message |
| :mod:`.qos` | QoS profiles, incompatible-QoS logging, publishers/subscriptions/inputs built with them |
| :mod:`.runs` | run ids in ``header.frame_id``, the filter that keeps runs of one domain apart |
| :mod:`.stamps` | integer-nanosecond stamps, stamping a lockstep answer |
| :mod:`.state_view` | a HeliState read from its serialized bytes (no message built) |
| :mod:`.parameters` | declared and checked parameters, the ``mode`` parameter, JSON-object parameters |
| :mod:`.joins` | the step joins (lockstep :class:`StepJoin`, realtime :class:`LatestJoin`) |
| :mod:`.executor` | the lean wait loop, a node's ``main()``, composition, the flush at exit |
| :mod:`.host` | a ROS_DOMAIN_ID per run or test, abandoned Fast DDS shared-memory ports |
| :mod:`.convert`, :mod:`.conventions` | message <-> plain data; the ROS-ecosystem dialect (no rclpy) |

Every public name is re-exported here, so ``import heli_graph as graph; graph.make_input(...)``
is the one spelling the nodes, tests and scripts use: the package is the API, the modules are
where a reader finds one concern. A module-level constant is read by the functions of its own
module: to change one at run time (a test), set it on that module (``heli_graph.executor``),
not on the package. This package imports rclpy, so the pure cores never import it.
"""
from rclpy.parameter import Parameter

from .executor import (FLUSH_TOTAL_S, GC_FREEZE_ENV, LeanExecutor, NodeGroup, flush_publishers,
                       freeze_start_up, run_node, spin_node, spin_nodes)
from .host import DOMAIN_LOCK_DIR, SHM_DIR, claim_domain_id, remove_abandoned_shm_ports
from .joins import LatestJoin, StepJoin
from .parameters import (JSON_PARAMETER_NOTE, MODES, ParameterError, choice_validator, declare,
                         declare_json_object, declare_mode, descriptor, parse_json_object,
                         settable)
from .qos import (GRAPH_DEPTH, INPUT_DEPTH, LATCHED_DEPTH, REALTIME_INPUT_DEPTH, clock_qos,
                  graph_qos, input_qos, latched_qos, make_input, make_publisher,
                  make_subscription, publisher_events, subscription_events)
from .runs import RUN_TAG, RunFilter, check_run_id, other_publishers, run_of, tag_frame
from .stamps import SimTimeRate, copy_answer_fields, set_stamp, stamp_ns
from .state_view import StateView, state_bytes
from .topics import (TOPIC_ATTITUDE_SETPOINT, TOPIC_CLOCK, TOPIC_DISTURBANCE, TOPIC_GNSS,
                     TOPIC_IMU, TOPIC_OBSERVER_ATTITUDE, TOPIC_OBSERVER_POSITION, TOPIC_ODOM,
                     TOPIC_REFERENCE, TOPIC_ROTOR_CMD, TOPIC_RUN_INFO, TOPIC_SIM_STATUS,
                     TOPIC_STATE, TOPIC_STATE_ESTIMATE, status_message)

__all__ = [
    # topics
    'TOPIC_STATE', 'TOPIC_STATE_ESTIMATE', 'TOPIC_IMU', 'TOPIC_GNSS', 'TOPIC_ODOM', 'TOPIC_CLOCK',
    'TOPIC_ROTOR_CMD', 'TOPIC_DISTURBANCE', 'TOPIC_REFERENCE', 'TOPIC_ATTITUDE_SETPOINT',
    'TOPIC_OBSERVER_POSITION', 'TOPIC_OBSERVER_ATTITUDE', 'TOPIC_SIM_STATUS', 'TOPIC_RUN_INFO',
    'status_message',
    # qos
    'GRAPH_DEPTH', 'INPUT_DEPTH', 'REALTIME_INPUT_DEPTH', 'LATCHED_DEPTH', 'graph_qos',
    'input_qos', 'latched_qos', 'clock_qos', 'publisher_events', 'subscription_events',
    'make_publisher', 'make_subscription', 'make_input',
    # runs
    'RUN_TAG', 'tag_frame', 'run_of', 'check_run_id', 'RunFilter', 'other_publishers',
    # stamps
    'stamp_ns', 'set_stamp', 'copy_answer_fields', 'SimTimeRate',
    # state_view
    'StateView', 'state_bytes',
    # parameters
    'MODES', 'declare_mode', 'descriptor', 'ParameterError', 'declare', 'JSON_PARAMETER_NOTE',
    'declare_json_object', 'parse_json_object', 'settable', 'choice_validator', 'Parameter',
    # joins
    'StepJoin', 'LatestJoin',
    # executor
    'LeanExecutor', 'flush_publishers', 'freeze_start_up', 'GC_FREEZE_ENV', 'run_node',
    'FLUSH_TOTAL_S', 'NodeGroup', 'spin_node', 'spin_nodes',
    # host
    'DOMAIN_LOCK_DIR', 'claim_domain_id', 'SHM_DIR', 'remove_abandoned_shm_ports',
]
