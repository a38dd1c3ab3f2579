"""A HeliState read straight from its serialized bytes (CDR), and written so, without the message.

Taking a HeliState the usual way builds a Python message of 13 objects (the message, its
header, its stamp, six Vector3s, its rotor inputs) through their generated constructors and
property setters, for a node that then reads a few fields: it was the largest part of a
controller's and of the trajectory and disturbance nodes' CPU per state in realtime (issue 29,
docs/graph.md "Where a realtime step's CPU goes"). :class:`StateView` reads the header and the
step at once and the 25 doubles with one ``struct.unpack_from`` when a value is asked for; the
numbers are the message's own (the same IEEE doubles), so every node computes exactly what it
computed from the message.

:func:`state_bytes` is the other way, for the simulator: the bytes of ``convert.state_msg(out)``
with a frame_id (4.7 µs instead of 122 µs for building the message and serializing it), which
``Publisher.publish`` sends as they are; the padding after the frame_id is zeros (Fast CDR leaves
what its buffer held there; no reader looks at it).

No rclpy: the layout is the one rmw_fastrtps writes (XCDR1, plain CDR, little or big endian,
from the encapsulation header), checked against ``rclpy.serialization.serialize_message`` in
test/test_heli_graph.py.
"""
import struct

from builtin_interfaces.msg import Time

# encapsulation: 0x00 0x00 big endian CDR, 0x00 0x01 little endian CDR (XCDR1)
_ENDIAN = {b'\x00\x00': '>', b'\x00\x01': '<'}
# after the header and the step: position, velocity_body, velocity_ground (3 each), roll,
# pitch, yaw, angular_velocity (3), flap_lon, flap_lat, mass, inertia (3), applied_inputs (4),
# acceleration_ground (3)
_N_DOUBLES = 28


class StateHeader:
    """The part of std_msgs/Header a node reads: ``stamp`` (builtin_interfaces/Time) and
    ``frame_id``."""

    __slots__ = ('stamp', 'frame_id')

    def __init__(self, stamp, frame_id):
        self.stamp = stamp
        self.frame_id = frame_id


class StateView:
    """An interfaces_pkg/HeliState read from its CDR bytes: ``header`` (``stamp``,
    ``frame_id``), ``step``, ``stamp_ns`` and :meth:`values` (the dict of
    ``convert.state_from_msg``).

    Raises ValueError for bytes that are not a HeliState of this layout (too short, an unknown
    encapsulation, a frame_id that is not UTF-8 or runs past the end).
    """

    __slots__ = ('header', 'step', 'stamp_ns', '_raw', '_at', '_end', '_values')

    def __init__(self, raw):
        end = _ENDIAN.get(bytes(raw[:2]))
        if end is None:
            raise ValueError(f'HeliState: unknown CDR encapsulation {bytes(raw[:4]).hex()}')
        try:
            sec, nanosec, n = struct.unpack_from(end + 'iII', raw, 4)
        except struct.error:
            raise ValueError(f'HeliState: {len(raw)} bytes, too short') from None
        body = 16 + n                      # after the frame_id's characters (with their NUL)
        at = 4 + ((body - 4 + 7) & ~7)     # the step: aligned to 8 from the body's start
        if n < 1 or at + 8 + 8 * _N_DOUBLES > len(raw):
            raise ValueError(f'HeliState: {len(raw)} bytes, frame_id of {n} bytes: not this layout')
        try:
            frame_id = bytes(raw[16:16 + n - 1]).decode('utf-8')
        except UnicodeDecodeError:
            raise ValueError('HeliState: frame_id is not UTF-8') from None
        self.header = StateHeader(Time(sec=sec, nanosec=nanosec), frame_id)
        self.stamp_ns = sec * 1_000_000_000 + nanosec
        self.step = struct.unpack_from(end + 'Q', raw, at)[0]
        self._raw, self._at, self._end = raw, at + 8, end
        self._values = None

    def values(self):
        """The state as ``convert.state_from_msg`` gives it (read once, then kept)."""
        if self._values is None:
            d = struct.unpack_from(f'{self._end}{_N_DOUBLES}d', self._raw, self._at)
            self._values = {
                'step': self.step,
                'stamp_ns': self.stamp_ns,
                'position_ned_m': d[0:3],
                'velocity_body_m_s': d[3:6],
                'velocity_ned_m_s': d[6:9],
                'euler_rad': d[9:12],
                'body_rates_rad_s': d[12:15],
                'mass_kg': d[17],
                'inertia_diag_kg_m2': d[18:21],
                'accel_ned_m_s2': d[25:28],
            }
            self._raw = None               # the bytes are no longer needed
        return self._values


_HEAD = struct.Struct('<4siII')
_BODY = struct.Struct('<Q28d')
_NAN3 = (float('nan'),) * 3      # an acceleration not known (convert.state_msg's rule)


def state_bytes(out, frame_id):
    """``Simulator.outputs()`` (or ``estimate()``) and a header frame_id -> the CDR bytes of
    the HeliState ``convert.state_msg(out)`` with that frame_id (little endian, XCDR1)."""
    f = frame_id.encode('utf-8') + b'\x00'
    n = len(f)
    sec, nanosec = divmod(int(out['stamp_ns']), 1_000_000_000)
    return b''.join((_HEAD.pack(b'\x00\x01\x00\x00', sec, nanosec, n), f,
                     b'\x00' * ((-(12 + n)) % 8),
                     _BODY.pack(int(out['step']), *out['position_ned_m'], *out['velocity_body_m_s'],
                                *out['velocity_ned_m_s'], *out['euler_rad'],
                                *out['body_rates_rad_s'], *out['flapping_rad'], out['mass_kg'],
                                *out['inertia_diag_kg_m2'], *out['applied_inputs'],
                                *out.get('accel_ned_m_s2', _NAN3))))
