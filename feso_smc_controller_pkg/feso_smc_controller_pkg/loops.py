"""Loop answerers: the per-step logic the controller nodes and the in-process runner share.

Pure Python (no rclpy, no ROS messages): plain dicts/tuples in, plain named tuples out, so a
lockstep graph run and an in-process run execute exactly the same code (docs/graph.md,
docs/control.md).

Rules (docs/graph.md, lockstep protocol):

- Every state step ``k`` gets an answer. A loop running slower than the state rate recomputes
  only when ``k % (state_rate_hz / loop_rate_hz) == 0`` and returns its held output otherwise.
- A repeated ``k`` returns the cached answer without touching the observers (idempotent).
- Non-finite inputs are a fault: the held output is returned, ``fault_count`` goes up, and no
  NaN is ever emitted.
"""

import math
from typing import NamedTuple

from .core.cascade import (AttitudeController, AttitudeSetpoint, PositionVelocityController,
                           Reference, RotorCommand, VehicleState)
from .core.gains import (BOUND_TYPES, BUILTIN_TYPES, AttitudeConfig, PositionConfig,
                         gains_from_doc, read_gain_doc)

__all__ = ['ChannelTelemetry', 'StepAnswerer', 'PositionLoop', 'AttitudeLoop', 'load_loops',
           'loop_configs', 'loops_from_configs', 'gain_path', 'gain_file',
           'STATE_KEYS', 'REFERENCE_KEYS']

NAN = float('nan')
STATE_KEYS = ('position_ned_m', 'velocity_ned_m_s', 'velocity_body_m_s', 'euler_rad',
              'body_rates_rad_s')
REFERENCE_KEYS = ('position_ned', 'velocity_ned', 'accel_ned', 'yaw_rad', 'yaw_rate_rad_s',
                  'yaw_acc_rad_s2', 'attitude_mode', 'attitude_rad', 'attitude_rate_rad_s',
                  'attitude_acc_rad_s2')


class ChannelTelemetry(NamedTuple):
    """One channel of a loop, as logged (ObserverChannel message fields).

    Attributes
    ----------
    name : str
        ``roll``, ``pitch``, ``yaw`` (attitude loop); ``x``, ``y``, ``z`` (position loop,
        z up); ``vx``, ``vy``, ``vz`` (velocity loop, z up).
    reference : float
        x_g of the channel (rad, m or m/s).
    measurement : float
        y of the channel (same unit).
    x1_hat, x2_hat, x3_hat, beta1, beta2, beta3 : float
        Observer state and gains (eq. 13/16); NaN for ``smc`` and ``smc_bl`` (no observer).
        ``feso_smc_gyro``: x1_hat, x2_hat = the measured y, ẏ (attitude), x3_hat the
        reduced-order observer's x̂3, beta1 = beta2 = 0, beta3 the tuned β3.
    s : float
        Sliding variable (eq. 5/19).
    u : float
        Limited channel output (channel unit, before the output-to-blade-pitch map).
    fault : str
        '' when healthy.
    """

    name: str
    reference: float
    measurement: float
    x1_hat: float
    x2_hat: float
    x3_hat: float
    beta1: float
    beta2: float
    beta3: float
    s: float
    u: float
    fault: str = ''



def _loop_period(loop, step):
    """The loop's period to integrate at state ``step``, or None when no loop period starts.

    A loop period starts at every state whose step crosses a multiple of the decimation
    (``step // decimation`` changed). In lockstep every state arrives, so that is each
    ``decimation``-th state and the period is ``dt_s`` exactly. In realtime a node that fell
    behind answers only the newest state (``heli_graph`` conflates its inputs): the loop then
    integrates over every period it skipped (``n * dt_s``), so its observers and integrators
    keep the plant's time instead of compressing it (docs/graph.md, "Timing").
    """
    tick = step // loop.decimation
    last = loop._tick
    if last is not None and tick == last:
        return None
    loop._tick = tick
    n = 1 if last is None or tick <= last else tick - last
    return loop.dt_s if n == 1 else loop.dt_s * n

def _decimation(state_rate_hz, loop_rate_hz, what):
    for n, v in (('state_rate_hz', state_rate_hz), (what, loop_rate_hz)):
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v <= 0:
            raise ValueError(f'{n}: must be a finite number > 0, got {v!r}')
    ratio = float(state_rate_hz) / float(loop_rate_hz)
    n = int(round(ratio))
    if n < 1 or abs(ratio - n) > 1e-9:
        raise ValueError(f'{what}: state_rate_hz / {what} = {state_rate_hz!r} / {loop_rate_hz!r} '
                         f'= {ratio!r} must be a whole number >= 1')
    return n


def _check_type(controller_type):
    from .plugins.registry import require
    require(controller_type)


def _check_builtin(controller_type):
    _check_type(controller_type)
    if controller_type not in BUILTIN_TYPES:
        raise ValueError(f'controller_type: {controller_type!r} is a plugin type: its loops are '
                         'plugins.loops.PluginPositionLoop / PluginAttitudeLoop '
                         '(loops_from_configs builds the right ones)')


def _finite_all(values):
    try:
        if math.isfinite(sum(values)):
            return True
    except TypeError:
        pass
    for v in values:
        if v is None or not math.isfinite(v):
            return False
    return True


def _vec(d, key, where):
    try:
        v = d[key]
    except KeyError:
        raise ValueError(f'{where}: missing key {key!r}') from None
    return tuple(map(float, v))


_NAN6 = (NAN,) * 6
_NAN3 = (NAN,) * 3


def _tel(names, refs, meas, core_tel, observer):
    # core ChannelTelemetry = (x̂1, x̂2, x̂3, β1, β2, β3, s, u, fault); ours prepends name,
    # reference and measurement (and has NaN observer fields for the bound types)
    make = ChannelTelemetry._make
    if observer:
        return [make((n, r, m) + t) for n, r, m, t in zip(names, refs, meas, core_tel)]
    return [make((n, r, m) + _NAN6 + t[6:]) for n, r, m, t in zip(names, refs, meas, core_tel)]


class StepAnswerer:
    """The per-step rules every loop answerer shares: :class:`PositionLoop`,
    :class:`AttitudeLoop` and the plugin types' ``plugins.loops.PluginPositionLoop`` /
    ``PluginAttitudeLoop`` (docs/graph.md, "Lockstep"; docs/plugins.md).

    - the same state step asked again (a lockstep retry, a duplicate) is answered from the
      cache, byte for byte, and nothing is integrated;
    - a new step computes (``_compute(state, other, dt)``) only when a loop period starts
      (:func:`_loop_period`: every ``decimation``-th state; the skipped periods in realtime),
      else it answers the output held since the last period;
    - a fault (:meth:`_fault`) holds the last output and counts, its telemetry saying why.

    A subclass sets ``decimation``, ``dt_s``, ``fault_count = 0``, ``_step = _tick = _cached =
    None`` and ``_held = (output, telemetry)``, and defines ``_compute``, which sets ``_held``
    or calls ``_fault``.
    """

    _period = _loop_period

    def answer(self, step, state, other):
        """Answer state ``step`` (>= 0): ``(output, telemetry, fault_count)``; ``other`` is the
        reference (position side) or the attitude setpoint (attitude side). Each subclass's
        docstring says what its ``state``, ``other`` and output hold."""
        if self._step is not None and step == self._step:
            return self._cached
        self._step = step
        dt = self._period(step)
        if dt is not None:
            self._compute(state, other, dt)
        out, tel = self._held
        self._cached = (out, tel, self.fault_count)
        return self._cached

    def _fault(self, why):
        self.fault_count += 1
        out, tel = self._held
        self._held = (out, [ChannelTelemetry(*t[:11], why) for t in tel])


class PositionLoop(StepAnswerer):
    """Position + velocity loops (Fig. 4) answering one state step at a time.

    Parameters
    ----------
    config : PositionConfig or None
        The position/velocity gains and collective map. ``None`` is allowed for attitude-only
        gain sets (Table 5): only ``attitude_mode`` references can then be answered.
    controller_type : {'smc', 'eso_smc', 'feso_smc', 'smc_bl', 'feso_smc_gyro', 'feso_smc_ro'}
        Must match the loops of ``config`` (ValueError otherwise).
    state_rate_hz, position_rate_hz : float
        The ratio must be a whole number (recompute every ``ratio``-th step).
    collective_trim_rad : float, optional
        Collective held in attitude mode. Default: ``config.collective_trim_rad``; required
        when ``config`` is None.

    Answering (:meth:`StepAnswerer.answer`, the shared per-step rules)
    ``answer(step, state, reference)`` answers state step k (>= 0) with ``(setpoint:
    AttitudeSetpoint, telemetry: list of ChannelTelemetry, fault_count: int)``, the telemetry's
    rows x, y, z, vx, vy, vz (z up; empty in attitude mode). ``state`` is a dict of
    ``position_ned_m, velocity_ned_m_s, velocity_body_m_s, euler_rad, body_rates_rad_s``
    (3-tuples of float; NED/FRD, SI); ``reference`` a dict of ``position_ned, velocity_ned,
    accel_ned`` (NED), ``yaw_rad, yaw_rate_rad_s, yaw_acc_rad_s2``, ``attitude_mode`` (bool),
    ``attitude_rad, attitude_rate_rad_s, attitude_acc_rad_s2`` (Euler angles and their
    derivatives; used in attitude mode).

    Notes
    -----
    Attitude mode (paper sec. 3.1): the setpoint is the reference's attitude (with its Euler
    rate and acceleration feed-forward) and the collective **holds the hover trim** (ours: the
    paper's attitude tests report attitude only; Table 5 has no vertical gains, and a held
    collective keeps the attitude loops free of any vertical-loop coupling). The altitude is
    therefore not held: after the payload drop the vehicle climbs (docs/results.md gives how
    much).
    """

    def __init__(self, config, controller_type, state_rate_hz=200.0, position_rate_hz=100.0,
                 collective_trim_rad=None):
        _check_builtin(controller_type)
        self.decimation = _decimation(state_rate_hz, position_rate_hz, 'position_rate_hz')
        self.dt_s = 1.0 / float(position_rate_hz)
        self.controller_type = controller_type
        if config is not None:
            if not isinstance(config, PositionConfig):
                raise ValueError(f'config: must be a PositionConfig or None, got {type(config)}')
            if config.position.controller_type != controller_type:
                raise ValueError(f'controller_type: {controller_type!r} differs from the config\'s '
                                 f'{config.position.controller_type!r}')
            self.core = PositionVelocityController(config)
            trim = config.collective_trim_rad if collective_trim_rad is None else collective_trim_rad
        else:
            self.core = None
            if collective_trim_rad is None:
                raise ValueError('collective_trim_rad: required when config is None (attitude-only)')
            trim = collective_trim_rad
        trim = float(trim)
        if not math.isfinite(trim):
            raise ValueError(f'collective_trim_rad: must be finite, got {trim!r}')
        self.collective_trim_rad = trim
        self.fault_count = 0
        self._step = None
        self._tick = None     # the last loop period computed (step // decimation)
        self._held = (AttitudeSetpoint(collective_rad=trim), [])
        self._cached = None

    def _compute(self, state, reference, dt):
        if bool(reference['attitude_mode']):
            a = _vec(reference, 'attitude_rad', 'reference')
            ad = _vec(reference, 'attitude_rate_rad_s', 'reference')
            add = _vec(reference, 'attitude_acc_rad_s2', 'reference')
            if not _finite_all(a + ad + add):
                self._fault('position: non-finite attitude reference')
                return
            sp = AttitudeSetpoint(a[0], a[1], a[2], ad[0], ad[1], ad[2], add[0], add[1], add[2],
                                  self.collective_trim_rad)
            self._held = (sp, [])
            return
        if self.core is None:
            raise ValueError('reference: attitude_mode is False but this PositionLoop has no '
                             'position/velocity gains (attitude-only gain set)')
        pos = _vec(state, 'position_ned_m', 'state')
        vel = _vec(state, 'velocity_ned_m_s', 'state')
        eul = _vec(state, 'euler_rad', 'state')
        rates = _vec(state, 'body_rates_rad_s', 'state')
        rp = _vec(reference, 'position_ned', 'reference')
        rv = _vec(reference, 'velocity_ned', 'reference')
        ra = _vec(reference, 'accel_ned', 'reference')
        yaw, yr, yacc = (float(reference[k]) for k in ('yaw_rad', 'yaw_rate_rad_s', 'yaw_acc_rad_s2'))
        if not _finite_all(pos + vel + eul + rates + rp + rv + ra + (yaw, yr, yacc)):
            self._fault('position: non-finite state or reference')
            return
        # the measured ground acceleration (HeliState.acceleration_ground): read by the velocity
        # loop only with acceleration_source: measured, which faults on a non-finite one (NaN
        # when the state has none)
        acc = state.get('accel_ned_m_s2')
        acc = _NAN3 if acc is None else tuple(map(float, acc))
        res = self.core.step(VehicleState(pos, vel, eul, rates, acc),
                             Reference(rp, rv, ra, yaw, yr), dt)
        if res.fault:  # a non-finite measured acceleration (the rest is checked above)
            self._fault(res.fault)
            return
        s = res.setpoint
        sp = AttitudeSetpoint(s.roll, s.pitch, s.yaw, s.roll_rate, s.pitch_rate, s.yaw_rate,
                              s.roll_acc, s.pitch_acc, yacc, s.collective_rad)
        obs = self.controller_type not in BOUND_TYPES
        up = (1.0, 1.0, -1.0)
        p_up = [up[i] * pos[i] for i in range(3)]
        v_up = [up[i] * vel[i] for i in range(3)]
        pr_up = [up[i] * rp[i] for i in range(3)]
        tel = (_tel(('x', 'y', 'z'), pr_up, p_up, res.position_telemetry, obs)
               + _tel(('vx', 'vy', 'vz'), res.velocity_command, v_up, res.velocity_telemetry, obs))
        self._held = (sp, tel)


class AttitudeLoop(StepAnswerer):
    """Attitude loop (roll, pitch, yaw -> lat, lon, tail) answering one state step at a time.

    Parameters
    ----------
    config : AttitudeConfig
    controller_type : {'smc', 'eso_smc', 'feso_smc', 'smc_bl', 'feso_smc_gyro', 'feso_smc_ro'}
        Must match ``config`` (ValueError otherwise).
    state_rate_hz, attitude_rate_hz : float
        The ratio must be a whole number.

    Answering (:meth:`StepAnswerer.answer`, the shared per-step rules)
    ``answer(step, state, setpoint)`` answers state step k with ``(command: RotorCommand,
    telemetry: list of ChannelTelemetry, fault_count: int)``: the command is (collective, lon,
    lat, tail) blade pitch, rad, the collective the setpoint's; the telemetry's rows roll,
    pitch, yaw. ``state`` as :class:`PositionLoop`'s (uses ``euler_rad`` and
    ``body_rates_rad_s``); ``setpoint`` an AttitudeSetpoint (from the position side's answer or
    the AttitudeSetpoint message's fields).
    """

    def __init__(self, config, controller_type, state_rate_hz=200.0, attitude_rate_hz=200.0):
        _check_builtin(controller_type)
        if not isinstance(config, AttitudeConfig):
            raise ValueError(f'config: must be an AttitudeConfig, got {type(config)}')
        if config.attitude.controller_type != controller_type:
            raise ValueError(f'controller_type: {controller_type!r} differs from the config\'s '
                             f'{config.attitude.controller_type!r}')
        self.decimation = _decimation(state_rate_hz, attitude_rate_hz, 'attitude_rate_hz')
        self.dt_s = 1.0 / float(attitude_rate_hz)
        self.controller_type = controller_type
        self.core = AttitudeController(config)
        self.fault_count = 0
        self._step = None
        self._tick = None     # the last loop period computed (step // decimation)
        self._held = (self.core._last.command, [])
        self._cached = None

    def _compute(self, state, sp, dt):
        eul = _vec(state, 'euler_rad', 'state')
        rates = _vec(state, 'body_rates_rad_s', 'state')
        vals = (sp.roll, sp.pitch, sp.yaw, sp.roll_rate, sp.pitch_rate, sp.yaw_rate, sp.roll_acc,
                sp.pitch_acc, sp.yaw_acc, sp.collective_rad)
        if not _finite_all(eul + rates + vals):
            self._fault('attitude: non-finite state or setpoint')
            return
        res = self.core.step(VehicleState((0.0, 0.0, 0.0), (0.0, 0.0, 0.0), eul, rates), sp, dt)
        c = res.command
        cmd = RotorCommand(float(c.collective_rad), float(c.lon_cyclic_rad),
                           float(c.lat_cyclic_rad), float(c.tail_collective_rad))
        obs = self.controller_type not in BOUND_TYPES
        yaw_meas = self.core._yaw_cont
        yaw_ref = yaw_meas + ((sp.yaw - yaw_meas + math.pi) % (2.0 * math.pi) - math.pi)
        tel = _tel(('roll', 'pitch', 'yaw'), (sp.roll, sp.pitch, yaw_ref),
                   (eul[0], eul[1], yaw_meas), res.telemetry, obs)
        self._held = (cmd, tel)


_CONFIG_DIR = None


def gain_file(table, controller_type):
    """Path of the shipped gain file for ``table`` (``table5``, ``table6``, ``tuned6`` ...).

    A file of the type's own, ``gains_<set>_<type>.yaml``, is taken first (the sets tuned per
    type by ``scripts/tune.sh``, e.g. ``optuna6r``). Otherwise ``eso_smc`` (tuner off) and
    ``feso_smc_gyro`` (gyro law, L from the file's β3) use the ``feso_smc`` file; ``feso_smc_ro``
    the ``feso_smc_gyro`` file, else the ``feso_smc`` one (reduced order in every loop unless the
    file's ``<loop>.observer_order`` says otherwise); ``smc_bl`` has
    its own (the smc file's gains plus φ, generated by
    :func:`~.core.gains.boundary_layer_width`). Looks in the source checkout's ``config/``
    first, then in the installed share directory.
    """
    import os
    _check_type(controller_type)
    if controller_type not in BUILTIN_TYPES:
        return _plugin_gain_file(table, controller_type)
    kind = controller_type if controller_type in BOUND_TYPES else 'feso_smc'
    name = str(table).replace('table', 'gains_table', 1) if str(table).startswith('table') \
        else f'gains_{table}'
    # realpath: a symlinked build (colcon --symlink-install) resolves to the source checkout,
    # so a gain file added to config/ is found before the next build installs it
    here = os.path.join(os.path.dirname(os.path.dirname(os.path.realpath(__file__))), 'config')
    dirs = [here]
    try:
        from ament_index_python.packages import get_package_share_directory
        dirs.append(os.path.join(get_package_share_directory('feso_smc_controller_pkg'), 'config'))
    except Exception:  # noqa: BLE001 - not installed / no ament: the source path only
        pass
    kinds = [controller_type] + (['feso_smc_gyro'] if controller_type == 'feso_smc_ro' else [])
    kinds += [kind] if kind not in kinds else []
    cands = [os.path.join(d, f'{name}_{k}.yaml') for k in kinds for d in dirs]
    for c in cands:
        if os.path.isfile(c):
            return c
    raise ValueError(f'table: no gain file for {table!r} / {controller_type!r} (looked for {cands})')


def _config_dirs():
    import os
    here = os.path.join(os.path.dirname(os.path.dirname(os.path.realpath(__file__))), 'config')
    dirs = [here]
    try:
        from ament_index_python.packages import get_package_share_directory
        dirs.append(os.path.join(get_package_share_directory('feso_smc_controller_pkg'), 'config'))
    except Exception:  # noqa: BLE001 - not installed / no ament: the source path only
        pass
    return dirs


def _plugin_gain_file(table, controller_type):
    """A plugin type's file for gain set ``table``: ``gains_<table>_<type>.yaml`` in its own
    ``gain_dirs``, then in this package's config/; else the type's ``default_gains`` (a set
    that has no file of this type, e.g. the paper's table5: the type's own default, and the
    run records which file it read). docs/plugins.md."""
    import os
    from .plugins.registry import get
    ct = get(controller_type)
    name = f'gains_{table}_{controller_type}.yaml'
    cands = [os.path.join(d, name) for d in tuple(ct.gain_dirs or ()) + tuple(_config_dirs())]
    for c in cands:
        if os.path.isfile(c):
            return c
    if ct.default_gains:
        if not os.path.isfile(ct.default_gains):
            raise ValueError(f'table: controller type {controller_type!r}: its default_gains '
                             f'{ct.default_gains} is not a file')
        return ct.default_gains
    raise ValueError(f'table: no gain file for {table!r} / {controller_type!r} (looked for {cands}; '
                     'the type declares no default_gains)')


def load_loops(gain_file_or_table, controller_type, state_rate_hz=200.0, attitude_rate_hz=200.0,
               position_rate_hz=100.0):
    """Build both loops from a gain file (path) or a shipped table name.

    Parameters
    ----------
    gain_file_or_table : str or os.PathLike
        A YAML path, or ``table5`` / ``table6`` / a tuned set name (see :func:`gain_file`).
    controller_type : {'smc', 'eso_smc', 'feso_smc', 'smc_bl', 'feso_smc_gyro', 'feso_smc_ro'}
    state_rate_hz, attitude_rate_hz, position_rate_hz : float

    Returns
    -------
    (PositionLoop, AttitudeLoop)
    """
    return loops_from_configs(*loop_configs(gain_file_or_table, controller_type), controller_type,
                              state_rate_hz, attitude_rate_hz, position_rate_hz)


def gain_path(gain_file_or_table, controller_type):
    """The YAML path :func:`load_loops` reads for ``gain_file_or_table``."""
    _check_type(controller_type)
    path = str(gain_file_or_table)
    if not (path.endswith('.yaml') or '/' in path):
        path = gain_file(path, controller_type)
    return path


def loop_configs(gain_file_or_table, controller_type):
    """The validated configs :func:`load_loops` builds its loops from: (AttitudeConfig,
    PositionConfig or None, collective trim or None); frozen, so they may be kept and shared."""
    path = gain_path(gain_file_or_table, controller_type)
    doc = read_gain_doc(path)          # parsed once (libyaml when available)
    att = gains_from_doc(doc, path, 'attitude_controller', controller_type)
    if controller_type not in BUILTIN_TYPES:       # a plugin type: both sections, always
        return att, gains_from_doc(doc, path, 'position_controller', controller_type), None
    pc = (doc.get('position_controller') or {}).get('ros__parameters') or {}
    if 'position' in pc:
        pos_cfg = gains_from_doc(doc, path, 'position_controller', controller_type)
        trim = None
    else:
        pos_cfg = None
        trim = (pc.get('collective') or {}).get('trim_rad')
        if trim is None:
            raise ValueError(f'{path}: position_controller.collective.trim_rad missing '
                             '(needed by an attitude-only gain file)')
    return att, pos_cfg, trim


def loops_from_configs(att, pos_cfg, trim, controller_type, state_rate_hz=200.0,
                       attitude_rate_hz=200.0, position_rate_hz=100.0):
    """Fresh (PositionLoop, AttitudeLoop) from :func:`loop_configs`' configs (a plugin type:
    plugins.loops.PluginPositionLoop, PluginAttitudeLoop)."""
    if controller_type not in BUILTIN_TYPES:
        from .plugins.loops import PluginAttitudeLoop, PluginPositionLoop
        return (PluginPositionLoop(pos_cfg, controller_type, state_rate_hz, position_rate_hz),
                PluginAttitudeLoop(att, controller_type, state_rate_hz, attitude_rate_hz))
    return (PositionLoop(pos_cfg, controller_type, state_rate_hz, position_rate_hz, trim),
            AttitudeLoop(att, controller_type, state_rate_hz, attitude_rate_hz))
