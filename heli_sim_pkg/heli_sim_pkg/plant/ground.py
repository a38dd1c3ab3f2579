"""The ground: a flat plane under the helicopter and the contact test of its skids (pure Python).

The ground is the horizontal plane at height ``ground_height_m`` above the world's z = 0 (NED:
``down = -ground_height_m``). The helicopter's lowest point is its skids, ``skid_height_m``
below the CG along the body z axis (aircraft file); with roll phi and pitch theta that point is
``skid_height_m * cos(phi) * cos(theta)`` below the CG in the world (the skids' width and length
are not modelled: a point under the CG). Contact: that point at or below the plane. The plant
has no ground reaction: a run that touches the ground ends there as ``crashed`` (a landing is
not modelled), with the time, the impact speed and the attitude (docs/plant.md, "The ground").
"""

import math

__all__ = ['skid_clearance_m', 'ground_contact', 'crash_reason']


def skid_clearance_m(state, ground_height_m, skid_height_m):
    """Height of the skids above the ground, m (<= 0: contact). ``state``: plant layout
    (down at 2, phi at 6, theta at 7)."""
    return (-float(ground_height_m) - float(state[2])
            - float(skid_height_m) * math.cos(state[6]) * math.cos(state[7]))


def ground_contact(state, velocity_ned, t_s, ground_height_m, skid_height_m):
    """None, or the crash record of a state that touches the ground.

    Returns
    -------
    dict or None
        ``t_s``; ``impact_speed_m_s`` (ground speed, NED norm); ``descent_rate_m_s`` (NED down
        velocity, > 0 descending); ``roll_deg``, ``pitch_deg``; ``position_ned_m`` (list);
        ``clearance_m`` (<= 0, how far below the plane the skids are at this sample);
        ``ground_height_m``.
    """
    c = skid_clearance_m(state, ground_height_m, skid_height_m)
    if not c <= 0.0:
        return None
    vn, ve, vd = (float(x) for x in velocity_ned)
    return {'t_s': float(t_s), 'impact_speed_m_s': math.sqrt(vn * vn + ve * ve + vd * vd),
            'descent_rate_m_s': vd, 'roll_deg': math.degrees(state[6]),
            'pitch_deg': math.degrees(state[7]),
            'position_ned_m': [float(state[0]), float(state[1]), float(state[2])],
            'clearance_m': c, 'ground_height_m': float(ground_height_m)}


def crash_reason(crash):
    """One line for a crash record (logs, the ``error`` of a status, a campaign row)."""
    return (f"crashed: ground contact at t = {crash['t_s']:.3f} s, impact speed "
            f"{crash['impact_speed_m_s']:.2f} m/s (descent {crash['descent_rate_m_s']:.2f} m/s), "
            f"roll {crash['roll_deg']:.1f} deg, pitch {crash['pitch_deg']:.1f} deg")
