"""Tests of symmetric3rpr.symbolic.section_ii: the claims of Section II (alternative coordinates for the workspace).

Verdicts and crosschecks are paired as ``tests/symbolic_support.py`` describes.
"""

import numpy as np
import pytest

from symmetric3rpr import symbolic as S
from symmetric3rpr import to_rigid_motion
from symmetric3rpr.cusps import cusp_points
from symmetric3rpr.symbolic import section_ii

from .symbolic_support import PSI, check_claim, deltoid_D, lamb, section_tests, sub

CLAIMS, CROSSCHECKS, crosscheck = section_tests(section_ii)


@crosscheck("rigid_motion_relation")
def chk_rigid_motion_relation(m):
    psi, r, g = 0.7, 0.3, -0.45
    phi, x, y = to_rigid_motion(psi, r, g)
    B = m.platform(psi, r, g)
    assert np.allclose(B[0], [x, y])
    v = B[1] - B[0]
    assert np.isclose(np.mod(np.arctan2(v[1], v[0]), 2 * np.pi), phi)


@crosscheck("psi_identification")
def chk_psi_identification(m):
    assert np.allclose(m.platform(PSI + np.pi, -0.4, -0.2), m.platform(PSI, 0.4, 0.2))


@crosscheck("leg_lengths")
def chk_leg_lengths(m):
    r, g = 0.37, -0.8
    B = m.platform(PSI, r, g)
    brute = np.sum((B - m.base) ** 2, axis=-1)
    assert np.allclose(brute, m.leg_lengths_squared(PSI, r, g))
    f = [lamb(e.subs(sub(m)), S.c, S.s, S.r, S.g) for e in S.derived_leg_lengths()]
    sym = np.stack([fi(np.cos(PSI), np.sin(PSI), r, g) + 0 * PSI for fi in f], -1)
    assert np.allclose(sym, brute)


@crosscheck("delta_formulas")
def chk_delta_formulas(m):
    rho = m.leg_lengths_squared(PSI, 0.2, 1.3)
    assert np.allclose((rho[:, 1:] - rho[:, :1]) / 4, m.deltas(PSI, 0.2))
    assert np.allclose(
        m.deltas(PSI, 0.2),
        (m.leg_lengths_squared(PSI, 0.2, -0.1)[:, 1:] - m.leg_lengths_squared(PSI, 0.2, -0.1)[:, :1]) / 4,
    )


@crosscheck("cubic_in_tan_psi")
def chk_cubic_in_tan_psi(m):
    poly = S.derived_cubic().as_expr().subs(sub(m))
    f = lamb([poly.coeff(S.t, k) for k in (3, 2, 1, 0)], S.delta2, S.delta3)
    delta = m.deltas(PSI, 0.25)
    for (d2, d3), psi in zip(delta, PSI, strict=True):
        co = np.array(f(d2, d3), dtype=float)
        assert np.allclose(co, m.cubic_coefficients(d2, d3))
        assert abs(np.polyval(co, np.tan(psi))) < 1e-9 * (1 + np.abs(co).sum() * (1 + abs(np.tan(psi)) ** 3))


@crosscheck("dkp_real_root_count")
def chk_dkp_real_root_count(m):
    D = deltoid_D(m)
    centre = cusp_points(m).mean(axis=0)
    for delta, expected in ((centre, 3), (centre + 3 * (1 + np.ptp(m.deltoid(31), axis=0)), 1)):
        rho1 = 1e6
        sol = m.direct_kinematics([rho1, rho1 + 4 * delta[0], rho1 + 4 * delta[1]])
        n = np.sum(~np.isnan(sol[:, 0])) // 2
        assert n == expected
        assert np.sign(D(*delta)) == (1 if expected == 3 else -1)


@crosscheck("r_from_psi")
def chk_r_from_psi(m):
    r = 0.6
    d2 = m.deltas(PSI, r)[:, 0]
    c = np.cos(PSI)
    assert np.allclose((m.b * c - d2 / (m.b * c)) / 2, r)


@crosscheck("g_two_opposite_solutions")
def chk_g_two_opposite_solutions(m):
    sol = m.direct_kinematics(m.leg_lengths_squared(0.4, 0.3, 0.9))
    real = sol[~np.isnan(sol[:, 0])]
    assert np.allclose(real[0::2, 2], -real[1::2, 2]) and np.all(real[1::2, 2] > 0)
    rho1 = m.leg_lengths_squared(0.4, 0.3, 0.9)[0]
    assert np.allclose(np.abs(real[:, 2]), np.sqrt(rho1 / 4 - real[:, 1] ** 2))


@crosscheck("t_infinity_iff_delta2_zero")
def chk_t_infinity_iff_delta2_zero(m):
    assert np.allclose(m.deltas(np.pi / 2, np.linspace(-2, 2, 7))[:, 0], 0.0)
    assert m.cubic_coefficients(0.0, 0.3)[0] == 0.0


@crosscheck("r_at_half_pi")
def chk_r_at_half_pi(m):
    r = np.linspace(-2, 2, 7)
    d3 = m.deltas(np.pi / 2, r)[:, 1]
    assert np.allclose((m.h**2 - d3) / (2 * m.h), r)


def test_every_claim_of_the_module_has_a_crosscheck():
    assert CLAIMS and set(CLAIMS) == set(CROSSCHECKS)


@pytest.mark.parametrize("name", CLAIMS)
def test_claim(name):
    check_claim(CROSSCHECKS, name)
