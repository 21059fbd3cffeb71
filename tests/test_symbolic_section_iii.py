"""Tests of symmetric3rpr.symbolic.section_iii: the claims of Section III (singularities).

Verdicts and crosschecks are paired as ``tests/symbolic_support.py`` describes.
"""

import numpy as np
import pytest
import sympy as sp

from symmetric3rpr import Manipulator, paper_example
from symmetric3rpr import symbolic as S
from symmetric3rpr.singularities import cusp_points, deltoid_rational, is_hypocycloid
from symmetric3rpr.surfaces import s2_points
from symmetric3rpr.symbolic import section_iii

from .symbolic_support import (
    PSI,
    RNG,
    check_claim,
    deltoid_D,
    lamb,
    roots13,
    section_tests,
    sub,
)

CLAIMS, CROSSCHECKS, crosscheck = section_tests(section_iii)


@crosscheck("singular_set_factorisation")
def chk_singular_set_factorisation(m):
    pose = np.array([0.3, 0.55, -0.7])
    eps = 1e-6
    J = np.empty((3, 3))
    for k in range(3):
        dp = np.zeros(3)
        dp[k] = eps
        J[:, k] = (m.leg_lengths_squared(*(pose + dp)) - m.leg_lengths_squared(*(pose - dp))) / (2 * eps)
    assert np.isclose(np.linalg.det(J), m.jacobian_determinant(*pose), rtol=1e-5)
    assert np.isclose(
        512 * m.b * m.h * pose[2] * (m.critical_r(pose[0]) - pose[1]), m.jacobian_determinant(*pose)
    )


@crosscheck("s1_is_cylinder_in_joint_space")
def chk_s1_is_cylinder_in_joint_space(m):
    # The correction: the paper's example has a point of cylinder and joint space off S1.
    ex = paper_example()
    t0 = -2.0
    delta = deltoid_rational(ex, t0)
    assert abs(deltoid_D(ex)(*delta)) < 1e-12  # on C, hence on the cylinder
    four_rg2 = 4 * ex.critical_r(np.arctan(t0)) ** 2
    level = 0.074
    assert level < four_rg2  # S1 needs rho1^2 >= 4 r_Gamma^2 at the tangency point
    rho = np.array([level, level + 4 * delta[0], level + 4 * delta[1]])
    assert np.all(rho > 0)
    sol = ex.direct_kinematics(rho)
    real = sol[~np.isnan(sol[:, 0])]
    assert len(real) == 2  # in the joint space
    assert np.all(np.abs(ex.jacobian_determinant(*real.T)) > 1e-3)  # nonsingular: not on S1
    assert np.allclose(ex.leg_lengths_squared(*real.T), rho)


@crosscheck("deltoid_equation_is_quartic")
def chk_deltoid_equation_is_quartic(m):
    pts = m.deltoid(101)
    D = deltoid_D(m)
    scale = np.abs(D(*(pts.T * 1.5))).max()
    assert np.abs(D(*pts.T)).max() < 1e-9 * scale
    assert S.deltoid_equation().total_degree() == 4


@crosscheck("jacobian_curve")
def chk_jacobian_curve(m):
    f = lamb(S.derived_critical_r().subs(sub(m)), S.c, S.s)
    assert np.allclose(f(np.cos(PSI), np.sin(PSI)), m.critical_r(PSI))
    # brute force: the jacobian of Phi by finite differences vanishes on r_Gamma
    eps = 1e-6
    r = m.critical_r(PSI)
    dpsi = (m.deltas(PSI + eps, r) - m.deltas(PSI - eps, r)) / (2 * eps)
    dr = (m.deltas(PSI, r + eps) - m.deltas(PSI, r - eps)) / (2 * eps)
    det = dpsi[:, 0] * dr[:, 1] - dpsi[:, 1] * dr[:, 0]
    assert np.abs(det).max() < 1e-6 * (1 + m.b * abs(m.h))


@crosscheck("critical_r_odd")
def chk_critical_r_odd(m):
    assert np.allclose(m.critical_r(PSI + np.pi), -m.critical_r(PSI))


@crosscheck("deltoid_parameterisation")
def chk_deltoid_parameterisation(m):
    assert np.allclose(deltoid_rational(m, np.tan(PSI)), m.deltas(PSI, m.critical_r(PSI)))
    f = lamb([e.subs(sub(m)) for e in S.derived_deltoid()], S.t)
    assert np.allclose(np.stack(f(np.tan(PSI)), -1), deltoid_rational(m, np.tan(PSI)))


@crosscheck("rational_quartic")
def chk_rational_quartic(m):
    # A random line meets C in at most 4 points: count sign changes along a dense closed trace.
    pts = m.deltoid(20001)
    for _ in range(5):
        a, bb = RNG.normal(size=2)
        cc = -(a * pts[:, 0] + bb * pts[:, 1]).mean()
        side = np.sign(a * pts[:, 0] + bb * pts[:, 1] + cc)
        assert np.sum(side[1:] != side[:-1]) <= 4


@crosscheck("stationary_cubic")
def chk_stationary_cubic(m):
    for t0 in roots13(m):
        eps = 1e-6
        dv = (deltoid_rational(m, t0 + eps) - deltoid_rational(m, t0 - eps)) / (2 * eps)
        gen = (deltoid_rational(m, t0 + 0.3) - deltoid_rational(m, t0 - 0.3)) / 0.6
        assert np.linalg.norm(dv) < 1e-6 * (1 + np.linalg.norm(gen))


@crosscheck("stationary_cubic_discriminant")
def chk_stationary_cubic_discriminant(m):
    a, b_, c_, d_ = (float(v) for v in S.stationary_cubic().as_expr().subs(sub(m)).as_poly(S.t).all_coeffs())
    disc = 18 * a * b_ * c_ * d_ - 4 * b_**3 * d_ + b_**2 * c_**2 - 4 * a * c_**3 - 27 * a**2 * d_**2
    b, d, h = m.b, m.d, m.h
    assert np.isclose(disc, 108 * (d * d + h * h) ** 2 * ((d - b) ** 2 + h * h) ** 2)


@crosscheck("three_real_cusps")
def chk_three_real_cusps(m):
    coeffs = [float(c) for c in S.stationary_cubic().as_expr().subs(sub(m)).as_poly(S.t).all_coeffs()]
    roots = np.roots(coeffs)
    assert np.all(np.abs(roots.imag) < 1e-9)
    assert np.allclose(np.sort(np.arctan(roots.real)), m.cusp_angles())


@crosscheck("cusp_angle_equation")
def chk_cusp_angle_equation(m):
    K = (m.d**2 - m.b * m.d - m.h**2) / ((m.b - 2 * m.d) * m.h)
    assert np.allclose(np.tan(3 * m.cusp_angles()), K)
    assert np.allclose(np.tan(3 * np.arctan(roots13(m))), K)


@crosscheck("only_three_singular_points")
def chk_only_three_singular_points(m):
    # |grad D| on C is small only near the cusps.
    D = S.deltoid_equation().as_expr().subs(sub(m))
    gx = lamb(sp.diff(D, S.delta2), S.delta2, S.delta3)
    gy = lamb(sp.diff(D, S.delta3), S.delta2, S.delta3)
    psi = np.linspace(-np.pi / 2, np.pi / 2, 2001)
    pts = m.deltas(psi, m.critical_r(psi))
    grad = np.hypot(gx(*pts.T), gy(*pts.T))
    dist = np.min(np.abs(np.angle(np.exp(2j * (psi[:, None] - m.cusp_angles()[None, :])))), axis=1)
    far = dist > 0.05
    assert grad[far].min() > 1e-4 * grad.max()
    assert np.isclose(grad[np.argsort(dist)[:3]].max() / grad.max(), 0.0, atol=1e-3)


@crosscheck("deltoid_shape")
def chk_deltoid_shape(m):
    # Curvature of psi -> Phi(psi, r_Gamma(psi)) by finite differences: one sign away from the cusps.
    psi = np.linspace(-np.pi / 2, np.pi / 2, 4001)
    away = np.min(np.abs(np.angle(np.exp(2j * (psi[:, None] - m.cusp_angles()[None, :])))), axis=1) > 0.04
    eps = 1e-4

    def curve(p):
        return m.deltas(p, m.critical_r(p))

    p0, pp, pm = curve(psi), curve(psi + eps), curve(psi - eps)
    v = (pp - pm) / (2 * eps)
    a = (pp - 2 * p0 + pm) / eps**2
    cross = v[:, 0] * a[:, 1] - v[:, 1] * a[:, 0]
    assert np.all(np.sign(cross[away]) == np.sign(m.b / m.h))


@crosscheck("sigma2_is_g_zero")
def chk_sigma2_is_g_zero(m):
    assert np.all(m.jacobian_determinant(PSI, 0.3, 0.0) == 0.0)
    assert np.all(m.jacobian_determinant(PSI, m.critical_r(PSI) + 0.1, 0.2) != 0.0)


@crosscheck("s2_elliptic_cylinder")
def chk_s2_elliptic_cylinder(m):
    r = 0.8
    c, s = np.cos(PSI), np.sin(PSI)
    rho = np.stack([2 * r + 0 * c, 2 * (r - m.b * c), 2 * (r - m.d * c - m.h * s)], -1)
    assert np.allclose(rho**2, s2_points(m, PSI, r))
    U, W = rho[:, 0] - rho[:, 1], rho[:, 0] - rho[:, 2]
    assert np.allclose((U / (2 * m.b)) ** 2 + ((W - m.d * U / m.b) / (2 * m.h)) ** 2, 1.0)


@crosscheck("four_r_squared")
def chk_four_r_squared(m):
    r = 0.45
    d2 = m.deltas(PSI, r)[:, 0]
    t = np.tan(PSI)
    assert np.allclose(d2**2 * (1 + t * t) / m.b**2 - 2 * d2 + m.b**2 / (1 + t * t), 4 * r * r)


@crosscheck("s2_implicit_quartic")
def chk_s2_implicit_quartic(m):
    Q = lamb(S.s2_equation().as_expr().subs(sub(m)), S.X, S.Y, S.Z)
    pts = s2_points(m, PSI, 0.7)
    off = pts + np.array([0.3, -0.2, 0.5])
    assert np.abs(Q(*pts.T)).max() < 1e-8 * np.abs(Q(*off.T)).max()


@crosscheck("example_hypocycloid")
def chk_example_hypocycloid(m):
    ex = paper_example()
    z = ex.deltoid(3001) - 0.25
    rad = np.hypot(z[:, 0], z[:, 1])
    assert np.isclose(rad.max(), np.sqrt(9 / 8), rtol=1e-6) and np.isclose(
        rad.min(), np.sqrt(1 / 8), rtol=1e-5
    )
    cz = ex.deltas(ex.cusp_angles(), ex.critical_r(ex.cusp_angles())) - 0.25
    assert np.allclose(np.hypot(cz[:, 0], cz[:, 1]), np.sqrt(9 / 8))
    # hypocycloid: |z|^2 = R^2 (5 + 4 cos 3 theta) with R = sqrt(2)/4 and theta = polar angle of a rolling point
    R = np.sqrt(2) / 4
    assert np.all((rad**2 >= R**2 - 1e-12) & (rad**2 <= 9 * R**2 + 1e-12))


def _numeric_hypocycloid(m):
    """Whether C is numerically a hypocycloid: equilateral cusps, and 601 points of C on the deltoid through them."""
    cusp = cusp_points(m)
    sides = np.linalg.norm(cusp - np.roll(cusp, 1, axis=0), axis=1)
    if np.ptp(sides) > 1e-9 * sides.max():
        return False
    centre = cusp.mean(axis=0)
    radius = np.linalg.norm(cusp[0] - centre)
    turn = np.arctan2(*(cusp[0] - centre)[::-1])
    rotated = (m.deltoid(601) - centre) @ np.array(
        [[np.cos(turn), -np.sin(turn)], [np.sin(turn), np.cos(turn)]]
    )
    x, y = (3 / radius) * rotated.T  # a cusp at (3, 0): the deltoid 2e^{it} + e^{-2it}, a quartic
    return bool(np.abs((x**2 + y**2) ** 2 + 18 * (x**2 + y**2) - 27 - 8 * (x**3 - 3 * x * y**2)).max() < 1e-8)


@crosscheck("hypocycloid_condition")
def chk_hypocycloid_condition(m):
    # Fourier series of delta2 + i delta3 along Gamma in T = 2 psi, by the FFT of the package's points.
    psi = np.linspace(0.0, np.pi, 64, endpoint=False)
    z = m.deltas(psi, m.critical_r(psi)) @ np.array([1.0, 1.0j])
    a = {k: np.mean(z * np.exp(-1j * k * 2 * psi)) for k in range(-5, 6)}
    assert all(abs(a[k]) < 1e-12 * abs(a[1]) for k in (-5, -4, -3, 3, 4, 5))
    P, Q, R, S_ = a[1], a[-1], a[2], a[-2]
    # an affine image of the deltoid 2e^{iT} + e^{-2iT}: |P| = 2|S|, |Q| = 2|R|, PQ = 4RS
    assert (
        np.isclose(abs(P), 2 * abs(S_)) and np.isclose(abs(Q), 2 * abs(R)) and np.isclose(P * Q, 4 * R * S_)
    )
    b, d, h = m.b, m.d, m.h
    common = (d * d + h * h) * ((b - d) ** 2 + h * h) / (16 * h * h)
    assert np.isclose(abs(P) ** 2, common * ((b - h) ** 2 + d * d))
    assert np.isclose(abs(Q) ** 2, common * ((b + h) ** 2 + d * d))
    # is_hypocycloid against the curve itself, on m and on both signs of h, with d = 0 or not, |h| = b or not
    special = [
        Manipulator(bb, dd, sign * bb * k)
        for bb in (1.0, 0.7)
        for sign in (1, -1)
        for dd, k in ((0.0, 1.0), (0.05, 1.0), (0.0, 1.3))
    ]
    for q in [m, *special]:
        expected = q.d == 0 and abs(q.h) == q.b
        assert is_hypocycloid(q) is expected is _numeric_hypocycloid(q), (q.b, q.d, q.h)


@crosscheck("example_cusp_angles")
def chk_example_cusp_angles(m):
    assert np.allclose(paper_example().cusp_angles(), [-5 * np.pi / 12, -np.pi / 12, np.pi / 4])


@crosscheck("example_sigma1_parameterisation")
def chk_example_sigma1_parameterisation(m):
    c, s = np.cos(PSI), np.sin(PSI)
    assert np.allclose(paper_example().critical_r(PSI), -c * (-1 - s * c + c * c))


@crosscheck("coordinates_straighten_surfaces")
def chk_coordinates_straighten_surfaces(m):
    # det J vanishes on r = r_Gamma(psi) for every g, and on g = 0 for every (psi, r).
    for g in (-1.3, 0.2, 2.0):
        assert np.allclose(m.jacobian_determinant(PSI, m.critical_r(PSI), g), 0.0, atol=1e-9)
    assert np.all(m.jacobian_determinant(PSI, 0.3 + 0 * PSI, 0.0) == 0.0)


def test_every_claim_of_the_module_has_a_crosscheck():
    assert CLAIMS and set(CLAIMS) == set(CROSSCHECKS)


@pytest.mark.parametrize("name", CLAIMS)
def test_claim(name):
    check_claim(CROSSCHECKS, name)
