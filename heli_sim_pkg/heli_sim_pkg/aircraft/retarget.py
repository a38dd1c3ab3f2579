"""Retarget a gain file to another aircraft: its plant-dependent values from that aircraft's
identification (pure: PyYAML + the plant; no rclpy).

A gain file holds the law's gains (c, k, b0, observer, fuzzy tuner: what the controller sees)
and, beside them, values that only map the controller's output onto this aircraft's blade pitch
(docs/control.md, test/test_closed_loop_mapping.py): ``attitude.output_to_blade_pitch``
K = b0 / b_real (quasi-steady, at the hover trim), ``attitude.trim_rad`` (lat, lon, tail),
``attitude.u_min/u_max`` = (blade-pitch limit - trim) / K, ``collective.trim_rad`` and
``collective.output_to_blade_pitch`` = velocity b0_z / b_real,vertical. :func:`retarget_gains`
recomputes exactly those for ``params`` and leaves every gain as it is, so the retargeted file
makes the new aircraft look, to the controller, like the one the gains were tuned on at low
frequency (the same b0); its rotor lag, damping and couplings stay its own.

A ``pid`` file has no b0: its outputs are blade pitch itself (rate PID -> cyclic / tail pitch,
``collective.per_accel`` rad per m/s^2). Its rule is the same idea written for that law
(:func:`retarget_pid_gains`): the file was made for a reference aircraft (its trims are that
aircraft's), and every value in blade-pitch units per unit of the law's input (rate P, I, D,
FF, the integrator limit and leak floor; ``per_accel``) is multiplied by b_ref / b_new of its
channel, so that the same error asks for the same angular (vertical) acceleration on the new
aircraft; angle P, the rate limit and the outer loops (in m/s and m/s^2) stay as they are, the
trims are the new aircraft's.
"""

import copy

from ..plant import control_effectiveness, trim_hover

__all__ = ['retarget_gains', 'retarget_pid_gains', 'plant_mapping', 'PID_OUTPUT_GAINS']

_ATT_CH = ('roll', 'pitch', 'yaw')
# the pid attitude values in blade-pitch units (scaled by b_ref / b_new per axis)
PID_OUTPUT_GAINS = ('rate_p', 'rate_i', 'rate_d', 'rate_ff', 'rate_imax', 'i_leak_min')


def plant_mapping(params, position_ned=(0.0, 0.0, -10.0)):
    """(trim, quasi-steady b_real per channel) of ``params`` at hover."""
    trim = trim_hover(params, position_ned=position_ned)
    return trim, control_effectiveness(params, trim).quasi_steady


def _is_pid(doc):
    try:
        return doc['attitude_controller']['ros__parameters']['controller_type'] == 'pid'
    except (KeyError, TypeError):
        return False


def _set_tag(out, tag):
    for node in out.values():
        rp = node.get('ros__parameters', {}) if isinstance(node, dict) else {}
        if tag is not None and 'gain_table' in rp:
            rp['gain_table'] = tag


def retarget_gains(doc, params, tag=None, position_ned=(0.0, 0.0, -10.0), reference=None):
    """A copy of the gain document ``doc`` (the parsed YAML) mapped onto ``params``.

    ``tag``: the new ``gain_table`` value (default: unchanged). A ``pid`` file is mapped by
    :func:`retarget_pid_gains` and needs ``reference`` (the HeliParams it was made for). Raises
    ValueError naming the missing key if ``doc`` is not a gain file.
    """
    if _is_pid(doc):
        if reference is None:
            raise ValueError('a pid gain file has no b0 map: retargeting it needs reference= '
                             '(the aircraft the file was made for)')
        return retarget_pid_gains(doc, params, reference, tag=tag, position_ned=position_ned)
    trim, qs = plant_mapping(params, position_ned)
    col, lon, lat, tail = trim.inputs
    out = copy.deepcopy(doc)
    try:
        att = out['attitude_controller']['ros__parameters']['attitude']
        b0 = att['b0']
    except (KeyError, TypeError) as exc:
        raise ValueError(f'not a gain file: missing attitude_controller.ros__parameters.attitude.b0 '
                         f'({exc})') from None
    k = [float(b0[i]) / qs[ch] for i, ch in enumerate(_ATT_CH)]
    trims = [lat, lon, tail]
    lims = [(-params.lat_cyclic_max_rad, params.lat_cyclic_max_rad),
            (-params.lon_cyclic_max_rad, params.lon_cyclic_max_rad),
            (params.tail_collective_min_rad, params.tail_collective_max_rad)]
    att['output_to_blade_pitch'] = k
    att['trim_rad'] = trims
    att['u_min'] = [(lo - t) / kk for (lo, _), t, kk in zip(lims, trims, k)]
    att['u_max'] = [(hi - t) / kk for (_, hi), t, kk in zip(lims, trims, k)]
    _set_tag(out, tag)
    pc = out.get('position_controller', {}).get('ros__parameters')
    if pc is not None:
        colsec = pc.setdefault('collective', {})
        colsec['trim_rad'] = col
        if 'velocity' in pc:
            colsec['output_to_blade_pitch'] = float(pc['velocity']['b0'][2]) / qs['vertical']
    return out


def _scalar(v):
    return float(v[0]) if isinstance(v, list) else float(v)


def retarget_pid_gains(doc, params, reference, tag=None, position_ned=(0.0, 0.0, -10.0),
                       trim_tol_rad=1e-6):
    """A copy of the ``pid`` gain document ``doc``, made for ``reference``, mapped onto ``params``.

    Per attitude axis (roll, pitch, yaw) every value of :data:`PID_OUTPUT_GAINS` is multiplied
    by b_ref / b_new (the quasi-steady angular acceleration per rad of that channel's blade
    pitch at hover, :func:`plant_mapping`), ``collective.per_accel`` by b_ref / b_new of the
    vertical channel; ``attitude.trim_rad`` and ``collective.trim_rad`` become ``params``'s
    hover trims. Everything else is left as it is. Raises ValueError if ``doc`` is not a pid
    file (a missing key named) or if its trims are not ``reference``'s (within
    ``trim_tol_rad``: the file was made for another aircraft).
    """
    ref_trim, ref_qs = plant_mapping(reference, position_ned)
    trim, qs = plant_mapping(params, position_ned)
    out = copy.deepcopy(doc)
    try:
        att = out['attitude_controller']['ros__parameters']['attitude']
        col = out['position_controller']['ros__parameters']['collective']
        file_trims = [float(x) for x in att['trim_rad']] + [_scalar(col['trim_rad'])]
        per_accel = _scalar(col['per_accel'])
        for key in PID_OUTPUT_GAINS:
            if len(att[key]) != 3:
                raise ValueError(f'pid gain file: attitude.{key} must have 3 values')
    except (KeyError, TypeError, IndexError) as exc:
        raise ValueError(f'not a pid gain file: missing attitude_controller / position_controller '
                         f'key {exc}') from None
    rcol, _, rlat, rtail = ref_trim.inputs
    want = [rlat, ref_trim.inputs[1], rtail, rcol]
    names = ('attitude.trim_rad[0] (lat)', 'attitude.trim_rad[1] (lon)',
             'attitude.trim_rad[2] (tail)', 'collective.trim_rad')
    for name, have, ref in zip(names, file_trims, want):
        if abs(have - ref) > trim_tol_rad:
            raise ValueError(f'pid gain file: {name} = {have!r} is not the reference aircraft\'s '
                             f'hover trim {ref!r}: the file was made for another aircraft')
    ratio = [ref_qs[ch] / qs[ch] for ch in _ATT_CH]
    for key in PID_OUTPUT_GAINS:
        att[key] = [float(v) * r for v, r in zip(att[key], ratio)]
    c, lon, lat, tail = trim.inputs
    att['trim_rad'] = [lat, lon, tail]
    pa = per_accel * ref_qs['vertical'] / qs['vertical']
    col['trim_rad'] = [c] if isinstance(col['trim_rad'], list) else c
    col['per_accel'] = [pa] if isinstance(col['per_accel'], list) else pa
    _set_tag(out, tag)
    return out
