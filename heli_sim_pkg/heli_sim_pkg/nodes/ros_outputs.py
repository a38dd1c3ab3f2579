"""The simulator's outputs in the ROS ecosystem's own dialect: /tf, /tf_static, /diagnostics.

A thin publisher helper of :class:`heli_sim_pkg.nodes.heli_sim_node.HeliSimNode` (issue 27): the
messages are built by :mod:`heli_graph.conventions` (no rclpy); this only declares the switch,
makes the publishers and calls it. docs/graph.md ("The ecosystem's topics") for rates and frames.
"""
import heli_graph as graph
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import TwistWithCovarianceStamped
from heli_graph import conventions
from sensor_msgs.msg import NavSatFix
from tf2_msgs.msg import TFMessage

DIAGNOSTIC_NAME = 'heli_sim: simulator'


class SimRosOutputs:
    """/tf at every state step, /tf_static once (latched), /diagnostics with each status,
    NavSatFix and the velocity twist with each GNSS fix."""

    def __init__(self, node):
        self.enabled = graph.declare(
            node, 'ros_conventions', True, 'Publish /tf (map -> base_link, base_link_estimate at '
            'every state step), /tf_static and /diagnostics (docs/graph.md).', read_only=True)
        self.previous = None   # the status of the last /diagnostics report
        self.origin = conventions.check_geodetic_origin(graph.declare(
            node, 'geodetic_origin', list(conventions.DEFAULT_GEODETIC_ORIGIN), 'WGS-84 latitude '
            '(deg), longitude (deg) and ellipsoidal height (m) of the NED origin, for '
            f'{conventions.TOPIC_NAVSAT} (docs/sensors.md).', read_only=True))
        if not self.enabled:
            return
        self.pub_navsat = self.pub_gnss_velocity = None
        layer = node.sim.layer
        if layer is not None and layer.gnss is not None:
            self.pub_navsat = graph.make_publisher(node, NavSatFix, conventions.TOPIC_NAVSAT)
            self.pub_gnss_velocity = graph.make_publisher(node, TwistWithCovarianceStamped,
                                                          conventions.TOPIC_GNSS_VELOCITY)
        self.pub_tf = graph.make_publisher(node, TFMessage, conventions.TOPIC_TF)
        self.pub_tf_static = graph.make_publisher(node, TFMessage, conventions.TOPIC_TF_STATIC,
                                                  graph.latched_qos())
        self.pub_diag = graph.make_publisher(node, DiagnosticArray, conventions.TOPIC_DIAGNOSTICS)

    def publish_static(self, stamp_ns=0):
        if self.enabled:
            self.pub_tf_static.publish(conventions.static_tf_message(stamp_ns))

    def publish_tf(self, truth, estimate):
        if self.enabled:
            self.pub_tf.publish(conventions.tf_message(truth, estimate))

    def publish_gnss(self, fix, sigmas, step_ns):
        if self.enabled and self.pub_navsat is not None:
            self.pub_navsat.publish(conventions.navsat_msg(fix, sigmas, step_ns, self.origin))
            self.pub_gnss_velocity.publish(conventions.gnss_twist_msg(fix, sigmas, step_ns))

    def publish_diagnostics(self, stamp_ns, status, final=False):
        """One report: the level over the last period (``final``: over the whole run)."""
        if not self.enabled:
            return
        level, text = conventions.sim_level(status, None if final else self.previous)
        self.previous = dict(status)
        self.pub_diag.publish(conventions.diagnostic_array(stamp_ns, [
            conventions.diagnostic_status(DIAGNOSTIC_NAME, level, text, status)]))
