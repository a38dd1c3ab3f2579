"""Record an in-process run (heli_sim_pkg.run.inprocess) to a rosbag2 bag with the graph's topics.

The messages are built with the same conversions the nodes use (``heli_graph.convert``) and
stamped as the graph stamps them (every answer carries the state's stamp and step), so
``scripts/analyze_bag.py`` reads an in-process bag exactly like a graph bag. The bytes come from
``rclpy.serialization.serialize_message`` (no DDS; rclpy is only the serializer here). They can
differ from the graph's wire bytes in CDR padding and trailing alignment only (docs/analysis.md,
"Wire vs serialize_message"); the decoded values are the same.

What differs from a graph bag: ``/heli/sim_status`` is written once, at the end (the graph's
simulator publishes it every second of wall time), and ``ObserverState.fault_count`` is 0 (the
loops' fault counters are not passed to the recorder callback; a fault still shows in the run's
result). The ecosystem's topics (issue 27: ``/tf``, ``/tf_static``, ``/heli/reference_pose``,
NavSatFix and the GNSS twist) are written as the nodes publish them; ``/diagnostics`` once, at
the end, from the final status.
"""
import json

from heli_graph import conventions, convert
from heli_graph import copy_answer_fields, tag_frame
from heli_graph.convert import FRAME_NED
from rclpy.serialization import serialize_message
from rosgraph_msgs.msg import Clock
from std_msgs.msg import String

from ..recording.bag import RECORDED_TOPICS, SplitBagWriter


class InProcessBagRecorder:
    """``recorder`` callback of :func:`heli_sim_pkg.run.inprocess.run_scenario` writing a bag.

    Parameters
    ----------
    bag_dir : str or Path
        New bag directory.
    scenario : heli_sim_pkg.world.scenario.Scenario
    controller_type : str
    rates : dict
        The run's rates (``inprocess.resolve_rates``), for ``/heli/run_info``.
    storage : {'mcap', 'sqlite3'}
    run_id : str
        Tags ``header.frame_id`` of the state and the estimate (and so of every answer) as a
        graph run with this ``run_id`` does (``heli_graph.tag_frame``); '' = untagged.
    """

    def __init__(self, bag_dir, scenario, controller_type, rates, storage='mcap', run_id=''):
        self.writer = SplitBagWriter(bag_dir, storage=storage, topics=RECORDED_TOPICS)
        self.controller_type = controller_type
        self.info = {'scenario': scenario.to_dict(), 'controller': controller_type,
                     'mode': 'inprocess', 'rates': rates, 'run_id': run_id}
        self.frame_id = tag_frame(FRAME_NED, run_id)
        self.last_ns = 0
        self.step_ns = int(round(1e9 / float(rates['state_rate_hz'])))

    def _write(self, topic, t_ns, msg):
        self.writer.write(topic, t_ns, serialize_message(msg))

    def __call__(self, step, out, ref, d, sp, att_tel, pos_tel, cmd, est=None, layer=None):
        t = out['stamp_ns']
        self.last_ns = t
        state = convert.state_msg(out)
        state.header.frame_id = self.frame_id
        if step == 0:
            self._write('/heli/run_info', t, String(data=json.dumps(self.info)))
            self._write(conventions.TOPIC_TF_STATIC, t, conventions.static_tf_message())
        self._write('/heli/state', t, state)
        # as heli_sim publishes them: the estimate (the truth's message on the ideal profile),
        # the IMU sample of the step, a GNSS fix when one is delivered
        if layer is None:
            estimate = state
        else:
            estimate = convert.state_msg(est)
            estimate.header.frame_id = self.frame_id
        self._write('/heli/state_estimate', t, estimate)
        if layer is not None and layer.imu is not None:
            gyro, accel = layer.last_imu
            self._write('/heli/imu', t, convert.imu_msg(t, gyro, accel, *layer.imu_white_sigma()))
        if layer is not None and layer.last_gnss is not None:
            msg = convert.gnss_msg(layer.last_gnss, step, self.step_ns)
            self._write('/heli/gnss', int(layer.last_gnss.measured_step) * self.step_ns, msg)
            t_fix = int(layer.last_gnss.measured_step) * self.step_ns
            self._write(conventions.TOPIC_NAVSAT, t_fix, conventions.navsat_msg(
                layer.last_gnss, layer.gnss.sigmas, self.step_ns))
            self._write(conventions.TOPIC_GNSS_VELOCITY, t_fix, conventions.gnss_twist_msg(
                layer.last_gnss, layer.gnss.sigmas, self.step_ns))
        self._write('/heli/odom', t, convert.odometry_msg(out))
        self._write(conventions.TOPIC_TF, t, conventions.tf_message(out, est if layer is not None else None))
        clock = Clock()
        clock.clock = state.header.stamp
        self._write('/clock', t, clock)
        ref_msg = copy_answer_fields(convert.reference_msg(ref), state)
        self._write('/heli/reference', t, ref_msg)
        self._write(conventions.TOPIC_REFERENCE_POSE, t, conventions.reference_pose_from_msg(ref_msg))
        self._write('/heli/disturbance', t, copy_answer_fields(convert.disturbance_msg(d), state))
        self._write('/heli/attitude_setpoint', t, copy_answer_fields(convert.setpoint_msg(sp), state))
        self._write('/heli/observer/position', t, copy_answer_fields(
            convert.observer_state_msg(self.controller_type, pos_tel, 0), state))
        self._write('/heli/rotor_cmd', t, copy_answer_fields(convert.rotor_command_msg(cmd), state))
        self._write('/heli/observer/attitude', t, copy_answer_fields(
            convert.observer_state_msg(self.controller_type, att_tel, 0), state))

    def close(self, result):
        from ..plant.ground import crash_reason
        """Write the final ``/heli/sim_status`` from the RunResult and close the bag."""
        status = {'node': 'inprocess', 'mode': 'inprocess', 'step': len(result.t_s) - 1,
                  'sim_time_s': float(result.t_s[-1]), 'wall_time_s': result.wall_time_s,
                  'realtime_factor': result.real_time_factor,
                  'finished': result.diverged is None and result.crashed is None,
                  'error': result.diverged if result.crashed is None else crash_reason(result.crashed),
                  'crashed': result.crashed, 'missed_commands': 0, 'late_commands': 0}
        status.update(result.sim_counters)
        self._write('/heli/sim_status', self.last_ns, String(data=json.dumps(status, sort_keys=True)))
        level, text = conventions.sim_level(status)
        self._write(conventions.TOPIC_DIAGNOSTICS, self.last_ns, conventions.diagnostic_array(
            self.last_ns, [conventions.diagnostic_status('inprocess: simulator', level, text, status,
                                                         hardware_id='inprocess')]))
        self.writer.close()


def run_to_bag(scenario, controller_type, bag_dir, storage='mcap', run_id='', **kw):
    """Run ``scenario`` in process and record it to ``bag_dir``; returns the RunResult.

    ``run_id`` tags the messages as a graph run with that id does.
    """
    from .inprocess import resolve_rates, run_scenario
    from ..world.scenario import Scenario, load_scenario

    if not isinstance(scenario, Scenario):
        scenario = load_scenario(scenario)
    rec = InProcessBagRecorder(bag_dir, scenario, controller_type,
                               resolve_rates(scenario, kw.get('rates')), storage, run_id)
    try:
        result = run_scenario(scenario, controller_type, recorder=rec, **kw)
    except BaseException:
        rec.writer.close()  # what was recorded stays readable
        raise
    rec.close(result)
    return result
