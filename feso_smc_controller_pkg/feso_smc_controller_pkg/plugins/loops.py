"""Loop answerers for plugin types: the per-step rules of ``loops.PositionLoop`` /
``loops.AttitudeLoop``, inherited from their base ``loops.StepAnswerer`` (decimation, idempotent
repeats, faults held and counted), around a plugin's law objects. The controller nodes and
the in-process runner's Python loop use these.
"""

import math

from ..core.cascade import AttitudeSetpoint, RotorCommand
from ..loops import StepAnswerer, _decimation, _finite_all, _vec
from .contract import AttitudeOutput, Estimate, PositionReference
from .gainfile import PluginConfig
from .registry import get

__all__ = ['PluginPositionLoop', 'PluginAttitudeLoop']


def _check_config(config, controller_type, node):
    if not isinstance(config, PluginConfig) or config.node_name != node:
        raise ValueError(f'config: must be the PluginConfig of {node}, got {type(config).__name__}')
    if config.controller_type != controller_type:
        raise ValueError(f"controller_type: {controller_type!r} differs from the config's "
                         f'{config.controller_type!r}')
    return get(controller_type)


class _PluginLoop(StepAnswerer):
    """A plugin law inside the loops' shared per-step rules (``loops.StepAnswerer``: a
    repeated step from the cache, decimation, faults held and counted)."""

    def _start(self, state_rate_hz, rate_hz, what):
        self.decimation = _decimation(state_rate_hz, rate_hz, what)
        self.dt_s = 1.0 / float(rate_hz)
        self.fault_count = 0
        self._step = None
        self._tick = None
        self._cached = None

    def reset(self):
        """Back to a fresh loop (the law's reset(), the held output, the counters)."""
        self.core.reset()
        self._step = self._tick = self._cached = None
        self.fault_count = 0
        self._held = self._initial


class PluginPositionLoop(_PluginLoop):
    """The position side of a plugin type (its ``position_law``) answering one state at a time.

    In attitude mode (the paper's attitude tests) the setpoint is the reference's attitude
    with its rates and accelerations and the collective holds ``collective.trim_rad``, as the
    built-in loops do (loops.PositionLoop); the law is not called."""

    def __init__(self, config, controller_type, state_rate_hz=200.0, position_rate_hz=100.0):
        self.ctype = _check_config(config, controller_type, 'position_controller')
        self.controller_type = controller_type
        self.config = config
        self._start(state_rate_hz, position_rate_hz, 'position_rate_hz')
        self.limits = config.limits
        self.collective_trim_rad = config.gains['collective']['trim_rad'][0]
        self.core = self.ctype.position_law(config.gains, config.limits)
        self._initial = self._held = (AttitudeSetpoint(collective_rad=self.collective_trim_rad), [])

    def _compute(self, state, reference, dt):
        if bool(reference['attitude_mode']):
            a = _vec(reference, 'attitude_rad', 'reference')
            ad = _vec(reference, 'attitude_rate_rad_s', 'reference')
            add = _vec(reference, 'attitude_acc_rad_s2', 'reference')
            if not _finite_all(a + ad + add):
                self._fault('position: non-finite attitude reference')
                return
            self._held = (AttitudeSetpoint(a[0], a[1], a[2], ad[0], ad[1], ad[2], add[0], add[1],
                                           add[2], self.collective_trim_rad), [])
            return
        est = Estimate(_vec(state, 'position_ned_m', 'state'), _vec(state, 'velocity_ned_m_s', 'state'),
                       _vec(state, 'euler_rad', 'state'), _vec(state, 'body_rates_rad_s', 'state'))
        ref = PositionReference(_vec(reference, 'position_ned', 'reference'),
                                _vec(reference, 'velocity_ned', 'reference'),
                                _vec(reference, 'accel_ned', 'reference'),
                                *(float(reference[k]) for k in ('yaw_rad', 'yaw_rate_rad_s',
                                                                'yaw_acc_rad_s2')))
        if not _finite_all(sum(est, ()) + sum(ref[:3], ()) + tuple(ref[3:])):
            self._fault('position: non-finite state or reference')
            return
        sp, tel = self.core.step(ref, est, dt, self.limits)
        sp = AttitudeSetpoint(*(float(x) for x in sp))
        if not _finite_all(tuple(sp)):
            self._fault(f'position: the {self.controller_type} law returned a non-finite setpoint')
            return
        self._held = (sp, list(tel))


class PluginAttitudeLoop(_PluginLoop):
    """The attitude side of a plugin type (its ``attitude_law``)."""

    def __init__(self, config, controller_type, state_rate_hz=200.0, attitude_rate_hz=200.0):
        self.ctype = _check_config(config, controller_type, 'attitude_controller')
        self.controller_type = controller_type
        self.config = config
        self._start(state_rate_hz, attitude_rate_hz, 'attitude_rate_hz')
        self.limits = config.limits
        self.core = self.ctype.attitude_law(config.gains, config.limits)
        trim = config.gains['attitude'].get('trim_rad', (0.0, 0.0, 0.0))
        self._initial = self._held = (RotorCommand(0.0, trim[1], trim[0], trim[2]), [])

    def _compute(self, state, sp, dt):
        eul = _vec(state, 'euler_rad', 'state')
        rates = _vec(state, 'body_rates_rad_s', 'state')
        vals = tuple(float(x) for x in sp)
        if not _finite_all(eul + rates + vals):
            self._fault('attitude: non-finite state or setpoint')
            return
        pos = state.get('position_ned_m', (math.nan,) * 3)
        vel = state.get('velocity_ned_m_s', (math.nan,) * 3)
        out, tel = self.core.step(AttitudeSetpoint(*vals), Estimate(tuple(pos), tuple(vel), eul,
                                                                     rates), dt, self.limits)
        out = AttitudeOutput(*(float(x) for x in out))
        if not _finite_all(tuple(out)):
            self._fault(f'attitude: the {self.controller_type} law returned a non-finite command')
            return
        self._held = (RotorCommand(float(sp.collective_rad), out.lon_cyclic_rad,
                                   out.lat_cyclic_rad, out.tail_collective_rad), list(tel))
