"""Z-Y-X kinematics against scipy.spatial.transform.Rotation."""

import math

import numpy as np
from scipy.spatial.transform import Rotation

from heli_sim_pkg.plant import euler_rate_matrix, rotation_body_to_ned

RNG = np.random.default_rng(12345)
ANGLES = [(RNG.uniform(-1.3, 1.3), RNG.uniform(-1.3, 1.3), RNG.uniform(-math.pi, math.pi))
          for _ in range(50)]


def test_r_eb_matches_scipy_zyx():
    for phi, theta, psi in ANGLES:
        ours = np.array(rotation_body_to_ned(phi, theta, psi))
        ref = Rotation.from_euler('ZYX', [psi, theta, phi]).as_matrix()
        np.testing.assert_allclose(ours, ref, atol=1e-14)


def test_r_eb_element_12_is_the_corrected_one():
    phi, theta, psi = 0.3, 0.4, 0.5
    r12 = rotation_body_to_ned(phi, theta, psi)[0][1]
    expected = (math.sin(theta) * math.sin(phi) * math.cos(psi)
                - math.cos(phi) * math.sin(psi))
    paper_typo = (math.sin(theta) * math.sin(psi) * math.cos(psi)
                  - math.cos(phi) * math.sin(psi))
    assert r12 == expected
    assert abs(r12 - paper_typo) > 1e-3


def test_r_eb_orthonormal():
    for phi, theta, psi in ANGLES:
        r = np.array(rotation_body_to_ned(phi, theta, psi))
        np.testing.assert_allclose(r @ r.T, np.eye(3), atol=1e-14)
        assert abs(np.linalg.det(r) - 1.0) < 1e-14


def test_euler_rate_matrix_against_scipy_composition():
    # alpha(t+h) = alpha + h E w must give R(alpha(t+h)) = R(alpha) exp([w h]) to O(h^2)
    h = 1e-6
    for phi, theta, psi in ANGLES:
        w = RNG.normal(size=3)
        e = np.array(euler_rate_matrix(phi, theta))
        da = e @ w * h
        r_euler = Rotation.from_euler('ZYX', [psi + da[2], theta + da[1], phi + da[0]])
        r_body = Rotation.from_euler('ZYX', [psi, theta, phi]) * Rotation.from_rotvec(w * h)
        diff = (r_euler.inv() * r_body).magnitude()
        assert diff < 1e-10


def test_euler_rate_matrix_inverse_is_the_standard_w_matrix():
    for phi, theta, _psi in ANGLES:
        e = np.array(euler_rate_matrix(phi, theta))
        w = np.array([[1.0, 0.0, -math.sin(theta)],
                      [0.0, math.cos(phi), math.sin(phi) * math.cos(theta)],
                      [0.0, -math.sin(phi), math.cos(phi) * math.cos(theta)]])
        np.testing.assert_allclose(e @ w, np.eye(3), atol=1e-12)
