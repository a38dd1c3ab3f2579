"""Z-Y-X Euler kinematics (paper eq. 25, 28, 29), NED ground frame, FRD body frame.

Pure-float functions (tuples of tuples) for the hot path; wrap with
``numpy.array`` where a matrix is wanted.
"""

import math


def rotation_body_to_ned(phi_rad, theta_rad, psi_rad):
    """Rotation matrix R_eb = Rz(psi) Ry(theta) Rx(phi) (paper eq. 28, corrected).

    Maps body (FRD) vectors to ground (NED) vectors: ``v_ned = R_eb @ v_body``.
    Element (1,2) is ``S(theta) S(phi) C(psi) - C(phi) S(psi)``; the paper's
    ``S(theta) S(psi) C(psi)`` is a typo.

    Parameters
    ----------
    phi_rad, theta_rad, psi_rad : float
        Roll, pitch, yaw, rad.

    Returns
    -------
    tuple of 3 tuples of 3 floats
        Row-major R_eb.
    """
    cf, sf = math.cos(phi_rad), math.sin(phi_rad)
    ct, st = math.cos(theta_rad), math.sin(theta_rad)
    cp, sp = math.cos(psi_rad), math.sin(psi_rad)
    return ((ct * cp, st * sf * cp - cf * sp, st * cf * cp + sf * sp),
            (ct * sp, st * sf * sp + cf * cp, st * cf * sp - sf * cp),
            (-st, sf * ct, cf * ct))


def euler_rate_matrix(phi_rad, theta_rad):
    """Matrix E of alpha_dot = E J (paper eq. 25/29): body rates -> Euler rates.

    Parameters
    ----------
    phi_rad, theta_rad : float
        Roll and pitch, rad (singular at theta = +-pi/2).

    Returns
    -------
    tuple of 3 tuples of 3 floats
        Row-major E, so that (phi_dot, theta_dot, psi_dot) = E (p, q, r).
    """
    cf, sf = math.cos(phi_rad), math.sin(phi_rad)
    ct, tt = math.cos(theta_rad), math.tan(theta_rad)
    return ((1.0, sf * tt, cf * tt),
            (0.0, cf, -sf),
            (0.0, sf / ct, cf / ct))
