"""rosbag2 bags of the simulation graph: topic table, typestore, sim-time stamps, a split writer.

Pure core: rosbags, PyYAML and the standard library; no rclpy. The recorder node
(:mod:`heli_sim_pkg.nodes.recorder_node`) wraps :class:`SplitBagWriter`; the offline analysis
(:mod:`heli_sim_pkg.analysis`) reads the bags with :func:`make_typestore`.

Bag layout (docs/analysis.md): ONE rosbag2 directory, several storage files
``<bagname>_<i>.mcap`` (or ``.db3``) split by SIM-time duration, ONE ``metadata.yaml`` (version 9)
listing every closed file. Message timestamps are the header stamps (sim time), not receive time.
"""

from __future__ import annotations

import contextlib
import io
import os
import re
import shutil
import sqlite3
import struct
from pathlib import Path
from typing import Dict, List, Mapping, Optional, Sequence, Union

import yaml
from rosbags.interfaces import (Connection, ConnectionExtRosbag2, MessageDefinition,
                                MessageDefinitionFormat, Qos, QosDurability, QosHistory,
                                QosLiveliness, QosReliability, QosTime)
from rosbags.rosbag2 import StoragePlugin, Writer
from rosbags.rosbag2.metadata import dump_qos_v9
from ruamel.yaml import YAML
from rosbags.typesys import Stores, get_types_from_msg, get_typestore

__all__ = ['GRAPH_TOPICS', 'ECOSYSTEM_TOPICS', 'RECORDED_TOPICS', 'INTERFACE_MSGS', 'HEADERLESS_TYPES', 'STORAGES',
           'make_typestore', 'interfaces_msg_dir', 'header_stamp_ns', 'SimStamper', 'graph_offered_qos',
           'SplitBagWriter', 'BagWriteError', 'BAG_VERSION', 'recover_bag', 'salvage_mcap',
           'recover_storage_file', 'unfinished_splits', 'build_metadata', 'write_metadata']

GRAPH_TOPICS: Dict[str, str] = {
    '/heli/state': 'interfaces_pkg/msg/HeliState',
    '/heli/state_estimate': 'interfaces_pkg/msg/HeliState',
    '/heli/imu': 'sensor_msgs/msg/Imu',
    '/heli/gnss': 'interfaces_pkg/msg/GnssFix',
    '/heli/odom': 'nav_msgs/msg/Odometry',
    '/clock': 'rosgraph_msgs/msg/Clock',
    '/heli/rotor_cmd': 'interfaces_pkg/msg/RotorCommand',
    '/heli/attitude_setpoint': 'interfaces_pkg/msg/AttitudeSetpoint',
    '/heli/reference': 'interfaces_pkg/msg/TrajectoryReference',
    '/heli/disturbance': 'interfaces_pkg/msg/Disturbance',
    '/heli/observer/position': 'interfaces_pkg/msg/ObserverState',
    '/heli/observer/attitude': 'interfaces_pkg/msg/ObserverState',
    '/heli/sim_status': 'std_msgs/msg/String',
    '/heli/run_info': 'std_msgs/msg/String',
}
"""Every topic of the graph (docs/graph.md) and its ROS 2 type name."""

ECOSYSTEM_TOPICS: Dict[str, str] = {
    '/tf': 'tf2_msgs/msg/TFMessage',
    '/tf_static': 'tf2_msgs/msg/TFMessage',
    '/diagnostics': 'diagnostic_msgs/msg/DiagnosticArray',
    '/heli/reference_pose': 'geometry_msgs/msg/PoseStamped',
    '/heli/gnss/fix': 'sensor_msgs/msg/NavSatFix',
    '/heli/gnss/velocity': 'geometry_msgs/msg/TwistWithCovarianceStamped',
}
"""The topics in the ROS ecosystem's own dialect (heli_graph.conventions, docs/graph.md)."""

RECORDED_TOPICS: Dict[str, str] = {**GRAPH_TOPICS, **ECOSYSTEM_TOPICS}
"""What a run's bag records (experiment.node_parameters) and the recorder accepts."""

INTERFACE_MSGS = ('RotorInputs', 'HeliState', 'RotorCommand', 'AttitudeSetpoint',
                  'TrajectoryReference', 'Disturbance', 'ObserverChannel', 'ObserverState',
                  'GnssFix')
"""The messages of interfaces_pkg (registered into the typestore)."""

GRAPH_DEPTH = 1000
"""History depth of the graph's data topics and /clock (heli_graph.GRAPH_DEPTH)."""
LATCHED_DEPTH = 1
"""History depth of the latched status topics (heli_graph.LATCHED_DEPTH)."""
LATCHED_TOPICS = ('/heli/sim_status', '/heli/run_info', '/tf_static')

HEADERLESS_TYPES = frozenset({'std_msgs/msg/String', 'tf2_msgs/msg/TFMessage'})
"""Types without a leading Header/Time: stamped with the latest stamp seen (:class:`SimStamper`)."""

STORAGES = {'mcap': StoragePlugin.MCAP, 'sqlite3': StoragePlugin.SQLITE3}
_SUFFIX = {'mcap': '.mcap', 'sqlite3': '.db3'}
BAG_VERSION = 9
"""rosbag2 metadata version written (what rosbags 0.11 and ROS 2 Jazzy write)."""


def interfaces_msg_dir() -> Path:
    """Directory with interfaces_pkg's .msg files.

    Looks in ``<prefix>/share/interfaces_pkg/msg`` for every prefix of ``AMENT_PREFIX_PATH``
    (the colcon install), then in the source tree (``<ws>/interfaces_pkg/msg``) as a fallback.

    Raises
    ------
    FileNotFoundError
        Naming every place looked in.
    """
    tried = []
    for prefix in filter(None, os.environ.get('AMENT_PREFIX_PATH', '').split(os.pathsep)):
        cand = Path(prefix) / 'share' / 'interfaces_pkg' / 'msg'
        tried.append(str(cand))
        if (cand / 'HeliState.msg').is_file():
            return cand
    here = Path(__file__).resolve()
    for parent in here.parents:
        cand = parent / 'interfaces_pkg' / 'msg'
        tried.append(str(cand))
        if (cand / 'HeliState.msg').is_file():
            return cand
    raise FileNotFoundError('interfaces_pkg .msg files not found; looked in: ' + ', '.join(tried))


def make_typestore():
    """A rosbags typestore: the ROS 2 Jazzy stores plus interfaces_pkg's messages.

    Returns
    -------
    rosbags.typesys.store.Typestore
        Knows every type of :data:`GRAPH_TOPICS`.
    """
    store = get_typestore(Stores.ROS2_JAZZY)
    msg_dir = interfaces_msg_dir()
    types = {}
    for name in INTERFACE_MSGS:
        path = msg_dir / f'{name}.msg'
        types.update(get_types_from_msg(path.read_text(encoding='utf8'),
                                        f'interfaces_pkg/msg/{name}'))
    store.register(types)
    return store


def header_stamp_ns(raw: Union[bytes, bytearray, memoryview]) -> int:
    """The leading stamp (std_msgs/Header.stamp or builtin_interfaces/Time) of a CDR message, ns.

    Every stamped graph message starts with a Header or a Time: after the 4-byte encapsulation
    header come ``int32 sec`` and ``uint32 nanosec`` (offset 4 and 8), in the byte order given by
    the encapsulation kind (byte 1: 0 = big endian, 1 = little endian; also the PL_CDR kinds 2/3).

    Parameters
    ----------
    raw : bytes
        The serialized message as it travels on the wire.

    Returns
    -------
    int
        ``sec * 1e9 + nanosec``.

    Raises
    ------
    ValueError
        ``raw`` shorter than 12 bytes or with an unknown encapsulation kind.
    """
    data = bytes(raw[:12])
    if len(data) < 12:
        raise ValueError(f'raw: {len(bytes(raw))} bytes is too short for a CDR message with a '
                         'stamp (need at least 12)')
    kind = data[1]
    if data[0] != 0 or kind not in (0, 1, 2, 3):
        raise ValueError(f'raw: unknown CDR encapsulation header {data[:4].hex()} '
                         '(expected 00 00/00 01/00 02/00 03)')
    fmt = '<iI' if kind in (1, 3) else '>iI'
    sec, nanosec = struct.unpack(fmt, data[4:12])
    return sec * 1_000_000_000 + nanosec


class SimStamper:
    """Bag timestamps in sim time: the header stamp, or for headerless topics the latest seen.

    Parameters
    ----------
    topics : Mapping[str, str]
        Topic -> type name (decides which topics have no header).
    """

    def __init__(self, topics: Mapping[str, str] = GRAPH_TOPICS):
        self._headerless = {t for t, typ in topics.items() if typ in HEADERLESS_TYPES}
        self.latest_ns = 0

    def stamp(self, topic: str, raw: bytes) -> int:
        """Timestamp (ns) to write ``raw`` of ``topic`` with; updates the latest stamp."""
        if topic in self._headerless:
            return self.latest_ns
        t_ns = header_stamp_ns(raw)
        self.latest_ns = max(self.latest_ns, t_ns)
        return t_ns


def _qos(depth: int, durability: QosDurability) -> Qos:
    unset = QosTime(0, 0)  # deadline, lifespan, lease duration: the ROS defaults (unset)
    return Qos(QosHistory.KEEP_LAST, depth, QosReliability.RELIABLE, durability, unset, unset,
               QosLiveliness.AUTOMATIC, unset, False)


def graph_offered_qos(topics: Sequence[str] = tuple(GRAPH_TOPICS)) -> Dict[str, List[Qos]]:
    """The graph's publisher QoS (docs/graph.md) per topic, for ``offered_qos_profiles``.

    Data topics: reliable, transient_local, keep_last 1000; ``/clock``: reliable, volatile, 1000;
    the latched status topics (``/heli/sim_status``, ``/heli/run_info``): reliable,
    transient_local, keep_last 1. The numbers are heli_graph's ``GRAPH_DEPTH`` and
    ``LATCHED_DEPTH`` (this module imports no rclpy, so they are repeated here; a test compares).
    """
    out = {}
    for topic in topics:
        if topic == '/clock':
            out[topic] = [_qos(GRAPH_DEPTH, QosDurability.VOLATILE)]
        elif topic in LATCHED_TOPICS:
            out[topic] = [_qos(LATCHED_DEPTH, QosDurability.TRANSIENT_LOCAL)]
        else:
            out[topic] = [_qos(GRAPH_DEPTH, QosDurability.TRANSIENT_LOCAL)]
    return out


_Dumper = getattr(yaml, 'CSafeDumper', yaml.SafeDumper)   # libyaml when there: 10x faster


def _yaml_dump(obj) -> str:
    return yaml.dump(obj, Dumper=_Dumper, default_flow_style=False, sort_keys=False)


class BagWriteError(OSError):
    """Writing the bag failed (disk full, I/O error): names the bag, the free space, what is kept.

    After it the writer is *failed*: every later ``write``/``flush``/``close`` is a no-op
    (``close``) or raises it again; ``metadata.yaml`` keeps listing every file closed before the
    error, and the unfinished split stays in its hidden temp dir for :func:`recover_bag`.
    ``errno`` is the underlying error's (28 = ENOSPC); ``str()`` is the message alone.
    """

    def __str__(self):
        return str(self.strerror)


def _free_bytes(path: Path) -> Optional[int]:
    for p in (path, *path.parents):
        try:
            return shutil.disk_usage(p).free
        except OSError:
            continue
    return None


def _fmt_bytes(n: Optional[int]) -> str:
    if n is None:
        return 'unknown'
    return f'{n} bytes ({n / 2**20:.2f} MiB)'


class SplitBagWriter:
    """One rosbag2 bag directory written as several storage files split by sim duration.

    Each split is written with rosbags' :class:`~rosbags.rosbag2.Writer` into a hidden temp
    directory inside the bag; when it is closed its storage file is moved into the bag directory
    as ``<bagname>_<i><suffix>`` and ``metadata.yaml`` is rewritten (atomically) to list every
    closed file. Inside the open split the data is pushed to the file every
    ``flush_duration_s`` of sim time (MCAP: the chunk is closed and written; sqlite3: the
    transaction is committed), so a crash (SIGKILL, power kept) loses less than
    ``flush_duration_s`` of sim time once the unfinished file is recovered
    (:func:`recover_bag`, ``scripts/recover_bag.py``; docs/recording.md). Each file carries every
    topic's connection and message definition (MCAP schemas / sqlite3 ``message_definitions``).

    Parameters
    ----------
    path : str or Path
        The bag directory. Must not exist, or be an empty directory.
    storage : {'mcap', 'sqlite3'}
    split_duration_s : float
        A new file starts when a message's timestamp is ``split_duration_s`` or more after the
        first timestamp of the open file (> 0).
    topics : Mapping[str, str]
        Topic -> ROS 2 type name; only these topics can be written.
    qos : Mapping[str, list of rosbags Qos], optional
        ``offered_qos_profiles`` per topic; default :func:`graph_offered_qos`.
    typestore : optional
        Where the message definitions come from; default :func:`make_typestore`.
    flush_duration_s : float or None
        Sim time after which the open chunk/transaction is written out: before a message whose
        timestamp is ``flush_duration_s`` or more after the first unflushed one (default 1.0;
        None or 0: only at split close, as before issue 13).

    Raises
    ------
    ValueError
        Bad ``storage``, ``split_duration_s``, ``flush_duration_s``, a non-empty ``path``, a
        topic type unknown to the typestore.
    """

    def __init__(self, path, storage: str = 'mcap', split_duration_s: float = 5.0,
                 topics: Mapping[str, str] = GRAPH_TOPICS,
                 qos: Optional[Mapping[str, Sequence[Qos]]] = None, typestore=None,
                 flush_duration_s: Optional[float] = 1.0):
        if storage not in STORAGES:
            raise ValueError(f'storage: {storage!r} is not supported (use one of '
                             f'{", ".join(STORAGES)})')
        try:
            split_duration_s = float(split_duration_s)
        except (TypeError, ValueError):
            raise ValueError(f'split_duration_s: {split_duration_s!r} is not a number') from None
        if not split_duration_s > 0 or split_duration_s != split_duration_s:
            raise ValueError(f'split_duration_s: {split_duration_s!r} must be > 0')
        try:
            flush_duration_s = float(flush_duration_s or 0.0)
        except (TypeError, ValueError):
            raise ValueError(f'flush_duration_s: {flush_duration_s!r} is not a number') from None
        if not flush_duration_s >= 0 or flush_duration_s == float('inf'):
            raise ValueError(f'flush_duration_s: {flush_duration_s!r} must be >= 0 and finite '
                             '(0: flush at split close only)')
        self.path = Path(path)
        if self.path.exists() and (not self.path.is_dir() or any(self.path.iterdir())):
            raise ValueError(f'path: {self.path} exists and is not an empty directory; '
                             'refusing to overwrite a bag')
        self.storage = storage
        self.split_ns = int(round(split_duration_s * 1e9))
        self.flush_ns = int(round(flush_duration_s * 1e9))
        self.topics = dict(topics)
        self.typestore = typestore if typestore is not None else make_typestore()
        for topic, typ in self.topics.items():
            if typ not in self.typestore.fielddefs:
                raise ValueError(f'topics: {topic}: type {typ!r} is unknown to the typestore')
        qos = graph_offered_qos(tuple(self.topics)) if qos is None else qos
        self.qos = {t: list(qos.get(t, [])) for t in self.topics}
        self.path.mkdir(parents=True, exist_ok=True)
        self._writer: Optional[Writer] = None
        self._conns = {}
        self._split_index = 0
        self._split_start_ns = None
        self._chunk_start_ns: Optional[int] = None   # first stamp not yet flushed
        self._chunk_max_ns = -1
        self._tmp_dir: Optional[Path] = None
        self._files: List[dict] = []          # per closed file: metadata 'files' entry
        self._topic_meta: Dict[str, dict] = {}  # topic -> topic_metadata (from rosbags)
        self._topic_counts: Dict[str, int] = {t: 0 for t in self.topics}
        self.counts: Dict[str, int] = {t: 0 for t in self.topics}
        """Messages written per topic (closed and open splits)."""
        self.safe_until_ns = -1
        """Latest timestamp of the data already on disk (closed files and flushed chunks)."""
        self.error: Optional[BagWriteError] = None
        """The write error that stopped this writer, if any."""
        self._specs: Dict[str, tuple] = {}
        self._qos_dumps: Dict[str, str] = {}
        for topic in self.topics:
            self._conn_spec(topic)
        self._closed = False

    # ------------------------------------------------------------------ public
    @property
    def files(self) -> List[str]:
        """Relative paths of the closed storage files, in order."""
        return [f['path'] for f in self._files]

    def write(self, topic: str, timestamp_ns: int, raw: bytes) -> None:
        """Write one serialized (CDR) message ``raw`` of ``topic`` at ``timestamp_ns``.

        Raises
        ------
        ValueError
            Unknown topic, negative timestamp, writer closed.
        BagWriteError
            The storage could not be written (disk full, I/O error); raised again on every
            later write.
        """
        if self.error is not None:
            raise self.error
        if self._closed:
            raise ValueError(f'write: the bag {self.path} is already closed')
        if topic not in self.topics:
            raise ValueError(f'topic: {topic!r} is not one of the recorded topics')
        timestamp_ns = int(timestamp_ns)
        if timestamp_ns < 0:
            raise ValueError(f'timestamp_ns: {timestamp_ns} must be >= 0 ({topic})')
        try:
            if self._writer is not None and timestamp_ns - self._split_start_ns >= self.split_ns:
                self._close_split()
            elif (self.flush_ns and self._chunk_start_ns is not None
                  and timestamp_ns - self._chunk_start_ns >= self.flush_ns):
                self._flush()
            if self._writer is None:
                self._open_split(timestamp_ns)
            self._writer.write(self._conns[topic], timestamp_ns, bytes(raw))
        except (OSError, sqlite3.Error) as exc:
            raise self._fail(exc, 'write') from None
        if self._chunk_start_ns is None:
            self._chunk_start_ns = timestamp_ns
        self._chunk_max_ns = max(self._chunk_max_ns, timestamp_ns)
        self.counts[topic] += 1

    def flush(self) -> None:
        """Write the open chunk (MCAP) / commit the open transaction (sqlite3) now.

        A no-op without unflushed data or after a write error. Raises :class:`BagWriteError`.
        """
        if self.error is not None:
            raise self.error
        if self._writer is None or self._chunk_start_ns is None:
            return
        try:
            self._flush()
        except (OSError, sqlite3.Error) as exc:
            raise self._fail(exc, 'flush') from None

    def split(self) -> None:
        """Close the open split now (if any); the next write starts a new file."""
        if self.error is not None:
            raise self.error
        if self._writer is not None:
            try:
                self._close_split()
            except (OSError, sqlite3.Error) as exc:
                raise self._fail(exc, 'close a split') from None

    def close(self) -> None:
        """Close the open split and write the final metadata.yaml. Idempotent.

        A bag with no message at all gets one empty file, so it is still a valid bag. After a
        write error it only releases the open file (the bag keeps what was on disk).

        Raises
        ------
        BagWriteError
            The last split or the metadata could not be written (the first such error only).
        """
        if self._closed:
            return
        if self.error is not None:
            self._closed = True
            return
        try:
            if self._writer is None and not self._files:
                self._open_split(0)
            if self._writer is not None:
                self._close_split()
        except (OSError, sqlite3.Error) as exc:
            self._closed = True
            raise self._fail(exc, 'close') from None
        self._closed = True

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()  # unlike rosbags' Writer: keep what was written, also on an exception
        return False

    # ----------------------------------------------------------------- private
    def _fail(self, exc: BaseException, what: str) -> BagWriteError:
        """Record the first write error, release the open file without writing more."""
        if self.error is not None:
            return self.error
        self._abandon_split()
        free = _free_bytes(self.path)
        kept = ('nothing yet' if self.safe_until_ns < 0 else
                f'messages up to sim time {self.safe_until_ns / 1e9:.3f} s (the newest on '
                'disk; a topic\'s message of that last step that arrived after the last '
                'flush may be missing)')
        reason = getattr(exc, 'strerror', None) or str(exc)
        self.error = BagWriteError(
            getattr(exc, 'errno', None) or 0,
            f'bag {self.path}: cannot {what} ({type(exc).__name__}: {reason}); free space on '
            f'its file system: {_fmt_bytes(free)}. On disk: {kept} '
            f'({len(self._files)} closed files listed in metadata.yaml; the unfinished split, if '
            f'any, is recovered by scripts/recover_bag.py {self.path})')
        return self.error

    def _abandon_split(self) -> None:
        """Drop the open rosbags Writer without writing anything more (its file stays)."""
        writer, self._writer = self._writer, None
        if writer is None or writer.storage is None:
            return
        storage = writer.storage
        with contextlib.suppress(Exception):
            if hasattr(storage, 'conn'):       # sqlite3: keep what was committed
                storage.conn.rollback()
                storage.conn.close()
            else:                              # MCAP: close the fd, never flush the buffer
                os.close(storage.bio.fileno())
        with contextlib.suppress(Exception):
            if not hasattr(storage, 'conn'):
                storage.bio.close()
        writer.storage = None

    def _flush(self) -> None:
        storage = self._writer.storage
        if hasattr(storage, 'conn'):           # sqlite3
            storage.conn.commit()
        else:                                  # MCAP (rosbags McapWriter, 0.11.9)
            if storage.chunk.msgs:
                storage.close_chunk()
            storage.bio.flush()
        self._chunk_start_ns = None
        self.safe_until_ns = max(self.safe_until_ns, self._chunk_max_ns)

    def _conn_spec(self, topic: str) -> tuple:
        """(msgdef, format, rihs01, dumped QoS) of ``topic``: computed once, reused per split.

        rosbags' ``Writer.add_connection`` regenerates the definition and YAML-dumps the QoS
        (pure-Python ruamel, ~20 ms per topic here) for every connection of every split, and
        ``Writer.close`` dumps the metadata twice (~0.9 s for 14 topics on this machine): too
        slow for a recorder that must stop within 2 s, so the split writer does that work once.
        """
        spec = self._specs.get(topic)
        if spec is None:
            typ = self.topics[topic]
            msgdef, _ = self.typestore.generate_msgdef(typ, ros_version=2)
            rihs01 = self.typestore.hash_rihs01(typ)
            fmt = ('ros2idl' if msgdef.startswith('=' * 80 + '\nIDL: ') else 'ros2msg')
            key = repr(self.qos[topic])
            if key not in self._qos_dumps:
                dumped = dump_qos_v9(list(self.qos[topic]))
                if not isinstance(dumped, str):   # what rosbags' Writer.add_connection does
                    stream = io.StringIO()
                    ruamel = YAML(typ='safe')
                    ruamel.default_flow_style = False
                    ruamel.dump(dumped, stream)
                    dumped = stream.getvalue().strip()
                self._qos_dumps[key] = dumped
            spec = self._specs[topic] = (msgdef, fmt, rihs01, self._qos_dumps[key])
        return spec

    def _open_split(self, start_ns: int) -> None:
        name = f'{self.path.name}_{self._split_index}'
        self._tmp_dir = self.path / f'.{name}.tmp'
        if self._tmp_dir.exists():
            shutil.rmtree(self._tmp_dir)
        self._tmp_dir.mkdir()
        writer = Writer(self._tmp_dir / name, version=BAG_VERSION,
                        storage_plugin=STORAGES[self.storage])
        writer.open()
        self._writer = writer
        self._conns = {}
        fmts = {'ros2msg': MessageDefinitionFormat.MSG, 'ros2idl': MessageDefinitionFormat.IDL}
        for topic, typ in self.topics.items():
            # = rosbags 0.11.9 Writer.add_connection, with the per-topic work cached
            msgdef, fmt, rihs01, dumped = self._conn_spec(topic)
            conn = Connection(id=len(writer.connections) + 1, topic=topic, msgtype=typ,
                              msgdef=MessageDefinition(fmts[fmt], msgdef), digest=rihs01,
                              msgcount=0, ext=ConnectionExtRosbag2(
                                  serialization_format='cdr',
                                  offered_qos_profiles=list(self.qos[topic])),
                              owner=writer)
            if typ not in writer.added_types:
                writer.storage.add_msgtype(conn)
                writer.added_types.add(typ)
            writer.storage.add_connection(conn, dumped)
            writer.connections.append(conn)
            writer.counts[conn.id] = 0
            self._conns[topic] = conn
        storage = writer.storage
        if hasattr(storage, 'conn'):
            storage.conn.commit()              # sqlite3: the topics and definitions at once
        else:
            storage.bio.flush()                # MCAP: the header is on disk from the start
        self._split_start_ns = start_ns
        self._chunk_start_ns = None

    def _close_split(self) -> None:
        writer = self._writer
        storage = writer.storage
        count = sum(writer.counts.values())
        start = writer.min_timestamp if count else 0
        duration = max(0, writer.max_timestamp - writer.min_timestamp) if count else 0
        dst = self.path / storage.path.name
        entry = {'path': dst.name, 'starting_time': {'nanoseconds_since_epoch': int(start)},
                 'duration': {'nanoseconds': int(duration)}, 'message_count': int(count)}
        topic_entries = []
        for topic, conn in self._conns.items():
            tmeta = {'name': topic, 'type': conn.msgtype, 'serialization_format': 'cdr',
                     'offered_qos_profiles': dump_qos_v9(list(self.qos[topic])),
                     'type_description_hash': conn.digest}
            topic_entries.append({'topic_metadata': tmeta,
                                  'message_count': int(writer.counts[conn.id])})
        # the per-file metadata rosbags embeds in the storage file (as Writer.close would)
        inner = {'version': BAG_VERSION, 'storage_identifier': self.storage,
                 'relative_file_paths': [dst.name], 'duration': entry['duration'],
                 'starting_time': entry['starting_time'], 'message_count': int(count),
                 'topics_with_message_count': topic_entries, 'compression_format': '',
                 'compression_mode': '', 'files': [entry], 'custom_data': None,
                 'ros_distro': 'rosbags'}
        storage.close(BAG_VERSION, _yaml_dump(inner).strip())
        writer.storage = None
        self._writer = None
        self._chunk_start_ns = None
        os.replace(storage.path, dst)
        shutil.rmtree(self._tmp_dir)
        self._tmp_dir = None
        self._files.append(entry)
        for e in topic_entries:
            name = e['topic_metadata']['name']
            self._topic_meta.setdefault(name, e['topic_metadata'])
            self._topic_counts[name] += e['message_count']
        self._split_index += 1
        self._write_metadata()
        self.safe_until_ns = max(self.safe_until_ns, self._chunk_max_ns)

    def _write_metadata(self) -> None:
        write_metadata(self.path, self.storage, self._files,
                       [{'topic_metadata': self._topic_meta[t],
                         'message_count': self._topic_counts[t]}
                        for t in self.topics if t in self._topic_meta])


def write_metadata(bag: Path, storage: str, files: List[dict], topics: List[dict]) -> None:
    """Write ``bag/metadata.yaml`` (version 9) atomically from per-file and per-topic entries."""
    nonempty = [f for f in files if f['message_count']]
    start = min((f['starting_time']['nanoseconds_since_epoch'] for f in nonempty), default=0)
    end = max((f['starting_time']['nanoseconds_since_epoch'] + f['duration']['nanoseconds']
               for f in nonempty), default=0)
    info = {
        'version': BAG_VERSION,
        'storage_identifier': storage,
        'relative_file_paths': [f['path'] for f in files],
        'duration': {'nanoseconds': end - start},
        'starting_time': {'nanoseconds_since_epoch': start},
        'message_count': sum(f['message_count'] for f in files),
        'topics_with_message_count': topics,
        'compression_format': '',
        'compression_mode': '',
        'files': files,
        'custom_data': None,
        'ros_distro': 'rosbags',
    }
    tmp = bag / 'metadata.yaml.tmp'
    try:
        tmp.write_text(_yaml_dump({'rosbag2_bagfile_information': info}), encoding='utf8')
        os.replace(tmp, bag / 'metadata.yaml')
    except BaseException:
        with contextlib.suppress(OSError):
            tmp.unlink()
        raise


# --------------------------------------------------------------------------- recovery
_MCAP_MAGIC = b'\x89MCAP0\r\n'


def _u(fmt: str, data: bytes, off: int):
    return struct.unpack_from(fmt, data, off)


def _mcap_string(data: bytes, off: int):
    (n,) = _u('<I', data, off)
    return data[off + 4:off + 4 + n].decode('utf8'), off + 4 + n


def _mcap_map(data: bytes, off: int) -> Dict[str, str]:
    (size,) = _u('<I', data, off)
    out, pos, end = {}, off + 4, off + 4 + size
    while pos < end:
        key, pos = _mcap_string(data, pos)
        val, pos = _mcap_string(data, pos)
        out[key] = val
    return out


def salvage_mcap(src) -> dict:
    """Every complete record of a (possibly truncated, unfinished) MCAP file of rosbags.

    Reads the records from the start up to the first incomplete or damaged one: schemas,
    channels and messages, also inside chunks (a chunk counts only when it is complete and its
    data decompresses; its CRC is checked when set).

    Returns
    -------
    dict
        ``schemas`` {id: (name, encoding, data)}, ``channels`` {id: (topic, schema_id,
        message_encoding, metadata dict)}, ``messages`` [(channel_id, log_time_ns, bytes)] in
        file order, ``complete`` (a footer was reached), ``stopped`` (why reading stopped, or
        None), ``bytes_used`` / ``bytes_total``.

    Raises
    ------
    ValueError
        Not an MCAP file (bad magic or header), naming the file.
    """
    from rosbags.rosbag2.storage_mcap import decompress  # rosbags 0.11.9: zstd/lz4/none + CRC
    src = Path(src)
    data = src.read_bytes()
    out = {'schemas': {}, 'channels': {}, 'messages': [], 'complete': False, 'stopped': None,
           'bytes_total': len(data), 'bytes_used': 0}
    if len(data) < 9 and _MCAP_MAGIC.startswith(data):
        out['stopped'] = f'empty file ({len(data)} bytes): nothing was written out yet'
        return out
    if len(data) < 8 or data[:8] != _MCAP_MAGIC:
        raise ValueError(f'{src}: not an MCAP file (bad magic)')

    def records(buf, pos, end, nested):
        while pos < end:
            if pos + 9 > end:
                return pos, f'record header cut at byte {pos}'
            op = buf[pos]
            (length,) = _u('<Q', buf, pos + 1)
            body_start, body_end = pos + 9, pos + 9 + length
            if body_end > end:
                return pos, f'record 0x{op:02x} at byte {pos} cut ({end - body_start} of ' \
                            f'{length} bytes)'
            body = buf[body_start:body_end]
            try:
                if op == 0x03:
                    (sid,) = _u('<H', body, 0)
                    name, o = _mcap_string(body, 2)
                    enc, o = _mcap_string(body, o)
                    (n,) = _u('<I', body, o)
                    out['schemas'][sid] = (name, enc, body[o + 4:o + 4 + n].decode('utf8'))
                elif op == 0x04:
                    cid, sid = _u('<HH', body, 0)
                    topic, o = _mcap_string(body, 4)
                    enc, o = _mcap_string(body, o)
                    out['channels'][cid] = (topic, sid, enc, _mcap_map(body, o))
                elif op == 0x05:
                    cid, _seq, log_time, _pub = _u('<HIQQ', body, 0)
                    out['messages'].append((cid, log_time, bytes(body[22:])))
                elif op == 0x06 and not nested:
                    _start, _end, usize, crc = _u('<QQQI', body, 0)
                    comp, o = _mcap_string(body, 28)
                    (csize,) = _u('<Q', body, o)
                    raw = decompress(bytes(body[o + 8:o + 8 + csize]), comp, usize, crc)
                    n_before = len(out['messages'])
                    _p, why = records(raw, 0, len(raw), True)
                    if why:  # a chunk is all or nothing
                        del out['messages'][n_before:]
                        return pos, f'chunk at byte {pos} damaged inside ({why})'
                elif op == 0x02 and not nested:  # footer: the file was closed
                    out['complete'] = True
                    return body_end, None
            except Exception as exc:  # noqa: BLE001 - any damage ends the usable part
                return pos, f'record 0x{op:02x} at byte {pos} damaged ({exc})'
            pos = body_end
        return pos, None

    if len(data) < 9 or data[8] != 0x01:
        raise ValueError(f'{src}: not an MCAP file (no header record)')
    used, why = records(data, 8, len(data), False)
    out['bytes_used'] = used
    out['stopped'] = why if why else (None if out['complete'] else 'end of file before a footer')
    return out


def rewrite_mcap(salvaged: dict, dst_dir: Path) -> Path:
    """Write the salvaged records as a new, complete MCAP file ``dst_dir/<dst_dir.name>.mcap``.

    Uses rosbags' own MCAP storage writer (so the file is what rosbags writes: chunked,
    indexed, with summary and footer). Messages of channels whose channel or schema record
    was lost are dropped (counted in the returned file's absence).
    """
    from rosbags.interfaces import (Connection, ConnectionExtRosbag2, MessageDefinition,
                                    MessageDefinitionFormat)
    from rosbags.rosbag2.enums import CompressionMode
    from rosbags.rosbag2.storage_mcap import McapWriter

    dst_dir = Path(dst_dir)
    dst_dir.mkdir(parents=True, exist_ok=True)
    writer = McapWriter(dst_dir, CompressionMode.NONE)
    fmt = {'ros2msg': MessageDefinitionFormat.MSG, 'ros2idl': MessageDefinitionFormat.IDL}
    conns = {}
    added = set()
    for cid, (topic, sid, enc, meta) in sorted(salvaged['channels'].items()):
        if sid not in salvaged['schemas']:
            continue
        name, senc, sdata = salvaged['schemas'][sid]
        conn = Connection(cid, topic, name,
                          MessageDefinition(fmt.get(senc, MessageDefinitionFormat.MSG), sdata),
                          '', 0, ConnectionExtRosbag2(enc, []), None)
        if name not in added:
            writer.add_msgtype(conn)
            added.add(name)
        writer.add_connection(conn, meta.get('offered_qos_profiles', ''))
        conns[cid] = conn
    for cid, t_ns, raw in salvaged['messages']:
        if cid in conns:
            writer.write(conns[cid], t_ns, raw)
    writer.close(BAG_VERSION, '')
    return writer.path


def salvage_sqlite3(src, dst_dir: Path) -> Path:
    """Copy an unfinished sqlite3 split (and its rollback journal) and keep the committed rows.

    Opening the copy with sqlite3 rolls a hot journal back (what a crash left uncommitted);
    rosbags then reads it. Returns the recovered ``dst_dir/<dst_dir.name>.db3``.
    """
    src = Path(src)
    dst_dir = Path(dst_dir)
    dst_dir.mkdir(parents=True, exist_ok=True)
    dst = dst_dir / f'{dst_dir.name}.db3'
    shutil.copyfile(src, dst)
    for ext in ('-journal', '-wal', '-shm'):
        side = src.with_name(src.name + ext)
        if side.exists():
            shutil.copyfile(side, dst.with_name(dst.name + ext))
    con = sqlite3.connect(str(dst))
    try:
        con.execute('SELECT count(*) FROM messages').fetchone()   # rolls back a hot journal
        con.execute('PRAGMA journal_mode=DELETE')
        con.commit()
    finally:
        con.close()
    return dst


def _storage_reader(path: Path):
    from rosbags.rosbag2.storage_mcap import McapReader
    from rosbags.rosbag2.storage_sqlite3 import Sqlite3Reader
    return (McapReader if path.suffix == '.mcap' else Sqlite3Reader)(path)


def file_entry_and_topics(path: Path):
    """Open one storage file with rosbags; its ``files`` entry and per-topic connections.

    Raises whatever rosbags raises on a damaged file.
    """
    from rosbags.rosbag2.metadata import dump_qos_v9
    reader = _storage_reader(path)
    reader.open()
    try:
        md = reader.metadata
        count = int(md.message_count)
        entry = {'path': path.name,
                 'starting_time': {'nanoseconds_since_epoch': int(md.start_time) if count else 0},
                 'duration': {'nanoseconds': int(md.end_time - md.start_time - 1) if count else 0},
                 'message_count': count}
        topics = []
        for c in reader.connections:
            qos = dump_qos_v9(list(c.ext.offered_qos_profiles))
            topics.append(({'name': c.topic, 'type': c.msgtype,
                            'serialization_format': c.ext.serialization_format,
                            'offered_qos_profiles': qos,
                            'type_description_hash': c.digest}, int(c.msgcount)))
    finally:
        reader.close()
    return entry, topics


_SPLIT_RE = re.compile(r'^(?P<name>.+)_(?P<index>\d+)(?P<suffix>\.mcap|\.db3)$')


def _index_of(path_name: str) -> int:
    m = _SPLIT_RE.match(path_name)
    return int(m.group('index')) if m else 1 << 30


def unfinished_splits(bag) -> List[Path]:
    """Storage files of splits that were never closed: ``<bag>/.<name>_<i>.tmp/<name>_<i>/...``."""
    bag = Path(bag)
    out = []
    for tmp in sorted(bag.glob('.*.tmp'), key=lambda p: _index_of(p.name[1:-4] + '.mcap')):
        if not tmp.is_dir():
            continue
        inner = tmp / tmp.name[1:-4]
        for suffix in ('.mcap', '.db3'):
            cand = inner / f'{inner.name}{suffix}'
            if cand.is_file():
                out.append(cand)
    return out


def build_metadata(bag: Path, storage: str, file_paths: Sequence[Path],
                   old_topics: Optional[Mapping[str, dict]] = None,
                   typestore=None) -> tuple:
    """``files`` and ``topics_with_message_count`` for the readable ``file_paths`` of a bag.

    Returns ``(files, topics, unreadable)`` where ``unreadable`` is ``[(name, reason)]``.
    The type hash comes from ``old_topics`` (the previous metadata) or ``typestore``.
    """
    files, counts, meta, unreadable = [], {}, {}, []
    for p in file_paths:
        try:
            entry, topics = file_entry_and_topics(p)
        except Exception as exc:  # noqa: BLE001 - rosbags raises many kinds on damage
            unreadable.append((p.name, f'{type(exc).__name__}: {exc}'))
            continue
        files.append(entry)
        for tmeta, n in topics:
            key = tmeta['name']
            counts[key] = counts.get(key, 0) + n
            if key not in meta:
                old = (old_topics or {}).get(key)
                if old and old.get('type') == tmeta['type']:
                    tmeta = dict(tmeta, type_description_hash=old.get(
                        'type_description_hash', '') or tmeta['type_description_hash'],
                        offered_qos_profiles=old.get('offered_qos_profiles',
                                                     tmeta['offered_qos_profiles']))
                elif not tmeta['type_description_hash'] and typestore is not None:
                    with contextlib.suppress(Exception):
                        tmeta['type_description_hash'] = typestore.hash_rihs01(tmeta['type'])
                meta[key] = tmeta
    topics = [{'topic_metadata': meta[t], 'message_count': counts[t]} for t in meta]
    return files, topics, unreadable


def recover_storage_file(src: Path, dst_dir: Path) -> dict:
    """Recover one unfinished or damaged storage file into ``dst_dir`` (a new directory).

    Returns ``{'path': recovered file or None (nothing recoverable: no channel record, an
    empty file), 'messages': n, 'note': str}``. Raises ValueError on a file that is not of
    this kind (bad magic, not a rosbag2 sqlite3 database).
    """
    src = Path(src)
    if src.suffix == '.db3':
        if src.stat().st_size == 0:
            return {'path': None, 'messages': 0, 'note': 'empty file: nothing committed yet'}
        path = salvage_sqlite3(src, dst_dir)
        con = sqlite3.connect(str(path))
        try:
            n = con.execute('SELECT count(*) FROM messages').fetchone()[0]
        except sqlite3.Error as exc:
            raise ValueError(f'{src}: not a rosbag2 sqlite3 file ({exc})') from None
        finally:
            con.close()
        return {'path': path, 'messages': int(n), 'note': 'committed rows kept'}
    salvaged = salvage_mcap(src)
    note = (f"{len(salvaged['messages'])} messages in complete records; reading stopped: "
            f"{salvaged['stopped']}; {salvaged['bytes_used']} of {salvaged['bytes_total']} bytes "
            'used')
    if not salvaged['channels']:
        return {'path': None, 'messages': 0, 'note': note}
    path = rewrite_mcap(salvaged, dst_dir)
    return {'path': path, 'messages': len(salvaged['messages']), 'note': note}


def recover_bag(bag, typestore=None) -> dict:
    """Make a bag whose recorder crashed (SIGKILL, disk full, power kept) readable again, in place.

    Steps: every unfinished split (``.<name>_<i>.tmp/``) is recovered into ``<name>_<i><sfx>``
    (MCAP: every complete chunk rewritten into a valid file; sqlite3: the committed rows);
    a listed file that rosbags cannot open is recovered the same way (the damaged original
    is kept as ``<file>.damaged``); a complete split file present but not listed (a crash
    between moving it and rewriting metadata.yaml) is listed; then metadata.yaml is rebuilt
    from the files themselves. Idempotent: a healthy bag is left as it is (metadata rewritten
    with the same content).

    Returns
    -------
    dict
        ``recovered`` [(file, messages, note)], ``unreadable`` [(file, reason)], ``files``
        (listed after recovery), ``message_count``.

    Raises
    ------
    ValueError
        ``bag`` is not a directory, or holds no storage file at all.
    """
    bag = Path(bag)
    if not bag.is_dir():
        raise ValueError(f'{bag}: not a directory (give the rosbag2 bag directory)')
    old = {}
    listed: List[str] = []
    meta_path = bag / 'metadata.yaml'
    if meta_path.is_file():
        with contextlib.suppress(Exception):
            old = yaml.safe_load(meta_path.read_text(encoding='utf8'))[
                'rosbag2_bagfile_information']
            listed = [Path(p).name for p in old.get('relative_file_paths', [])]
    old_topics = {e['topic_metadata']['name']: e['topic_metadata']
                  for e in (old.get('topics_with_message_count') or [])
                  if isinstance(e, dict) and 'topic_metadata' in e}
    recovered, unreadable = [], []
    work = bag / '.recover.tmp'
    if work.exists():
        shutil.rmtree(work)
    # 1. unfinished splits
    for src in unfinished_splits(bag):
        dst = bag / src.name
        if dst.exists():
            continue
        res = recover_storage_file(src, work / src.stem)
        if res['path'] is not None and res['messages']:
            os.replace(res['path'], dst)
            recovered.append((dst.name, res['messages'], 'unfinished split: ' + res['note']))
        else:
            recovered.append((src.name, 0, 'unfinished split removed, nothing in it was '
                                           'written out: ' + res['note']))
        shutil.rmtree(work / src.stem, ignore_errors=True)
        shutil.rmtree(src.parent.parent, ignore_errors=True)
    # 2. listed files rosbags cannot open
    for name in listed:
        p = bag / name
        if not p.is_file():
            unreadable.append((name, 'listed in metadata.yaml but missing'))
            continue
        try:
            file_entry_and_topics(p)
        except Exception as exc:  # noqa: BLE001
            try:
                res = recover_storage_file(p, work / p.stem)
            except Exception as exc2:  # noqa: BLE001
                unreadable.append((name, f'{type(exc).__name__}: {exc}; recovery failed: '
                                         f'{exc2}'))
                continue
            os.replace(p, p.with_name(p.name + '.damaged'))
            if res['path'] is None:
                unreadable.append((name, f'{type(exc).__name__}: {exc}; nothing recoverable '
                                         f"({res['note']}); kept as {name}.damaged"))
                continue
            os.replace(res['path'], p)
            recovered.append((name, res['messages'], f'damaged ({type(exc).__name__}: {exc}): '
                                                     + res['note']))
    shutil.rmtree(work, ignore_errors=True)
    # 3. every split file present, listed or not, in index order
    present = sorted((p for p in bag.iterdir() if p.is_file() and _SPLIT_RE.match(p.name)),
                     key=lambda p: (_index_of(p.name), p.name))
    if not present:
        raise ValueError(f'{bag}: no storage file (.mcap/.db3) to recover')
    storages = {p.suffix for p in present}
    if len(storages) > 1:
        raise ValueError(f'{bag}: holds both .mcap and .db3 files; cannot make one bag of them')
    storage = 'mcap' if storages == {'.mcap'} else 'sqlite3'
    store = typestore
    if store is None:
        with contextlib.suppress(Exception):
            store = make_typestore()
    files, topics, bad = build_metadata(bag, storage, present, old_topics, store)
    unreadable += [b for b in bad if b[0] not in {u[0] for u in unreadable}]
    write_metadata(bag, storage, files, topics)
    return {'recovered': recovered, 'unreadable': unreadable,
            'files': [f['path'] for f in files],
            'message_count': sum(f['message_count'] for f in files)}


# ---------------------------------------------------------------------- coverage at the end of a run
STEP_TOPICS = ('/heli/state', '/heli/state_estimate', '/heli/odom', '/clock')
"""Topics the simulator publishes once per state step (``/heli/imu`` too when the bag has it): a
complete bag holds each of them for every step flown (docs/recording.md, "Coverage check")."""
OPTIONAL_STEP_TOPICS = ('/heli/imu',)
"""Per-step topics of the profiles with sensors only: checked per step when the bag has any."""
GAP_MIN_S = 0.1
"""The answering nodes' topics (commands, setpoints, references, disturbances, observers) are
checked for gaps: no message for longer than this or 5 of the topic's own median periods."""
UNCHECKED_TOPICS = ('/heli/sim_status', '/heli/run_info', '/tf_static', '/diagnostics', '/heli/gnss',
                    '/heli/gnss/fix', '/heli/gnss/velocity')
"""Latched (depth 1: not one message per step), paced by wall time (``/diagnostics``: 1 Hz of
wall time and on events, so a fast lockstep run has seconds of sim time between two) or
event-driven (GNSS deliveries, and their NavSatFix and twist): not checked."""


def _spans(missing_steps: Sequence[int], step_ns: int) -> List[List[float]]:
    """Runs of consecutive missing step numbers as [first, last] sim-time spans (s)."""
    spans: List[List[float]] = []
    start = prev = None
    for k in missing_steps:
        if start is None:
            start = prev = k
        elif k == prev + 1:
            prev = k
        else:
            spans.append([start * step_ns * 1e-9, prev * step_ns * 1e-9])
            start = prev = k
    if start is not None:
        spans.append([start * step_ns * 1e-9, prev * step_ns * 1e-9])
    return spans


def bag_stamps(bag) -> Dict[str, List[int]]:
    """The timestamps (ns, sim time) of every message of a closed bag, per topic, in bag order.

    Reads the storage files listed in ``metadata.yaml`` (rosbags, no message is decoded). An
    unfinished split of a killed recorder is not listed: run ``scripts/recover_bag.py`` first.

    Raises
    ------
    ValueError
        Naming the bag, when rosbags cannot read it.
    """
    from rosbags.rosbag2 import Reader
    stamps: Dict[str, List[int]] = {}
    try:
        with Reader(Path(bag)) as reader:
            for conn in reader.connections:
                stamps.setdefault(conn.topic, [])
            for conn, t_ns, _raw in reader.messages():
                stamps[conn.topic].append(int(t_ns))
    except Exception as exc:  # noqa: BLE001 - rosbags raises many kinds on a bad bag
        raise ValueError(f'{bag}: cannot read the bag to check its coverage '
                         f'({type(exc).__name__}: {exc})') from None
    return stamps


def topic_coverage(stamps: Mapping[str, Sequence[int]], step_ns: int, last_step: int,
                   not_per_step: Sequence[str] = ()) -> dict:
    """Per-topic coverage of a run's bag against the steps flown (0 .. ``last_step``).

    Parameters
    ----------
    stamps : Mapping[str, Sequence[int]]
        Topic -> message timestamps (ns of sim time), e.g. from :func:`bag_stamps`.
    step_ns : int
        The state period (ns).
    last_step : int
        The simulator's last step (its final status ``step``): states 0 .. last_step were sent.
    not_per_step : Sequence[str]
        Topics of :data:`STEP_TOPICS` published at a lower rate in this run (the realtime
        viewer rate of /heli/odom): checked for gaps as the other topics are.

    Returns
    -------
    dict
        ``complete`` (bool), ``steps`` (last_step + 1), ``topics``: topic -> ``{'messages': n,
        'missing_steps': m (per-step topics) or None, 'gaps_s': [[a, b], ...]}`` (sim-time spans
        with nothing of the topic: for a per-step topic the first and last missing step; for
        another topic the two messages around the silence), ``problems`` (one line per
        incomplete topic, naming it and its gaps).
    """
    step_ns = int(step_ns)
    last_step = int(last_step)
    steps = last_step + 1
    step_topics = [t for t in STEP_TOPICS if t not in not_per_step] + [
        t for t in OPTIONAL_STEP_TOPICS if stamps.get(t)]
    topics = {}
    problems = []
    for topic in step_topics:
        have = {int(round(t / step_ns)) for t in stamps.get(topic, ())}
        missing = [k for k in range(steps) if k not in have]
        gaps = _spans(missing, step_ns)
        topics[topic] = {'messages': len(stamps.get(topic, ())), 'missing_steps': len(missing),
                         'gaps_s': gaps}
    end_s = last_step * step_ns * 1e-9
    for topic, ts in stamps.items():
        if topic in topics or topic in UNCHECKED_TOPICS or not ts:
            continue
        t = sorted(set(int(x) for x in ts if x <= last_step * step_ns))
        if len(t) < 2:
            topics[topic] = {'messages': len(ts), 'missing_steps': None, 'gaps_s': []}
            continue
        periods = sorted(b - a for a, b in zip(t, t[1:]))
        limit = max(GAP_MIN_S * 1e9, 5 * periods[len(periods) // 2])
        gaps = [[a * 1e-9, b * 1e-9] for a, b in zip(t, t[1:]) if b - a > limit]
        if last_step * step_ns - t[-1] > limit:
            gaps.append([t[-1] * 1e-9, end_s])
        topics[topic] = {'messages': len(ts), 'missing_steps': None, 'gaps_s': gaps}
    for topic, c in topics.items():
        if not c['gaps_s']:
            continue
        spans = ', '.join(f'{a:.3f}-{b:.3f} s' for a, b in c['gaps_s'][:5])
        more = f' and {len(c["gaps_s"]) - 5} more' if len(c['gaps_s']) > 5 else ''
        if c['missing_steps'] is not None:
            problems.append(f'{topic}: {c["missing_steps"]} of {steps} steps missing '
                            f'(sim time {spans}{more})')
        else:
            problems.append(f'{topic}: no message over sim time {spans}{more}')
    return {'complete': not problems, 'steps': steps, 'topics': topics, 'problems': problems}
