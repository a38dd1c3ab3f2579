"""Test node: republish every interfaces_pkg message from /rt/in/<Name> on /rt/out/<Name>."""
import sys

import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy

sys.path.insert(0, __file__.rsplit('/', 1)[0])
from msg_fill import INTERFACE_MSGS, msg_class  # noqa: E402


class Echo(Node):
    def __init__(self):
        super().__init__('roundtrip_echo')
        qos = QoSProfile(depth=50, reliability=ReliabilityPolicy.RELIABLE)
        self._pubs = {}
        for name in INTERFACE_MSGS:
            cls = msg_class(f'interfaces_pkg/{name}')
            pub = self.create_publisher(cls, f'/rt/out/{name}', qos)
            self.create_subscription(cls, f'/rt/in/{name}', pub.publish, qos)


def main():
    rclpy.init()
    node = Echo()
    try:
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        node.destroy_node()
        rclpy.try_shutdown()


if __name__ == '__main__':
    main()
