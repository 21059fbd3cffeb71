"""Tests of symmetric3rpr.symbolic.section_v: the claims of Section V (assembly modes and motion planning).

Verdicts and crosschecks are paired as ``tests/symbolic_support.py`` describes.
"""

import numpy as np
import pytest
import sympy as sp

from symmetric3rpr import paper_example
from symmetric3rpr import symbolic as S
from symmetric3rpr.assembly_modes import aspect_regions, characteristic_r
from symmetric3rpr.cusps import cusp_points
from symmetric3rpr.symbolic import derivations as D
from symmetric3rpr.symbolic import section_v

from .symbolic_support import PSI, check_claim, deltoid_D, lamb, section_tests, sub

CLAIMS, CROSSCHECKS, crosscheck = section_tests(section_v)


@crosscheck("lift_along_111")
def chk_lift_along_111(m):
    psi, r, g, lam = 0.2, 0.5, 0.3, 1.7
    lifted = m.leg_lengths_squared(psi, r, np.sqrt(g * g + lam * lam / 4))
    assert np.allclose(lifted, m.leg_lengths_squared(psi, r, g) + lam**2)
    assert np.sign(m.jacobian_determinant(psi, r, g)) == np.sign(
        m.jacobian_determinant(psi, r, np.sqrt(g * g + lam * lam / 4))
    )


@crosscheck("new_solutions_one_in_each_aspect")
def chk_new_solutions_one_in_each_aspect(m):
    psi = PSI
    r = m.critical_r(PSI) + 0.3
    assert np.all(m.aspect(psi, r, 0.4) == -m.aspect(psi, r, -0.4))


@crosscheck("nu_delta_coordinates")
def chk_nu_delta_coordinates(m):
    rho = np.array([1.3, 2.1, 0.7])
    M = np.array([[1, 1, 1], [-0.25, 0.25, 0], [-0.25, 0, 0.25]])
    assert np.allclose(np.linalg.solve(M, M @ rho), rho)
    assert np.allclose(M @ (rho + 0.5) - M @ rho, [1.5, 0, 0])


@crosscheck("s2_section_oval")
def chk_s2_section_oval(m):
    # The section nu = 400 of S2, traced as Phi(psi, r_+): convex (one sign of turning), winding once around C.
    nu = 400.0
    psi = np.linspace(0, 2 * np.pi, 2001)
    c, s = np.cos(psi), np.sin(psi)
    L, Q = (m.b + m.d) * c + m.h * s, (m.b * c) ** 2 + (m.d * c + m.h * s) ** 2
    r = (8 * L + np.sqrt(64 * L**2 - 48 * (4 * Q - nu))) / 24
    assert np.allclose(m.leg_lengths_squared(psi, r, 0.0).sum(axis=-1), nu)
    pts = m.deltas(psi, r)
    v = np.gradient(pts, axis=0)
    a = np.gradient(v, axis=0)
    cross = v[:, 0] * a[:, 1] - v[:, 1] * a[:, 0]
    assert np.all(np.sign(cross[5:-5]) == np.sign(cross[5]))
    C = m.deltoid(301)
    rel = pts - C.mean(axis=0)
    angle = np.unwrap(np.arctan2(rel[:, 1], rel[:, 0]))
    assert np.isclose(abs(angle[-1] - angle[0]), 2 * np.pi, atol=1e-6)
    assert np.hypot(*rel.T).min() > np.hypot(*(C - C.mean(axis=0)).T).max()


@crosscheck("three_inside_one_outside")
def chk_three_inside_one_outside(m):
    centre = cusp_points(m).mean(axis=0)
    far = centre + 3 * (1 + np.ptp(m.deltoid(31), axis=0))
    for delta, n in ((centre, 3), (far, 1)):
        rho1 = 1e6
        sol = m.direct_kinematics([rho1, rho1 + 4 * delta[0], rho1 + 4 * delta[1]])
        real = sol[~np.isnan(sol[:, 0])]
        asp = m.aspect(*real.T)
        assert np.sum(asp == 1) == n and np.sum(asp == -1) == n


@crosscheck("labels_connected_regions")
def chk_labels_connected_regions(m):
    # Random poses (g > 0): each is joined to the centre of the region of its label (aspect_regions) by an
    # explicit path -- along r at fixed psi to the middle of its band (or beyond the characteristic curve for
    # label 0), then along psi -- on which the package's label never changes: same label, one region.
    rng = np.random.default_rng(5)
    regions = aspect_regions(m)
    for psi0, u in zip(rng.uniform(0, 2 * np.pi, 40), rng.uniform(-0.6, 0.95, 40), strict=True):
        for below in (True, False):
            rG, edge = m.critical_r(psi0), characteristic_r(m, psi0)[0 if below else 1]
            r0 = rG + u * (edge - rG) if u > 0 else edge + u * (edge - rG)  # u < 0: beyond the edge
            label = int(m.assembly_mode_label(psi0, r0, 0.5))
            u_mid = 0.5 if label else 1.5
            path_r = np.linspace(r0, rG + u_mid * (edge - rG), 30)
            if label:
                (reg,) = [
                    x for x in regions if x["side"] == ("below" if below else "above") and x["label"] == label
                ]
                a, b = reg["psi_range"]
                k = np.floor((psi0 - a) / (2 * np.pi))
                assert (
                    a + 2 * np.pi * k <= psi0 <= b + 2 * np.pi * k
                )  # the pose lies in that region's psi range
                path_psi = np.linspace(psi0, (a + b) / 2 + 2 * np.pi * k, 60)
            else:
                path_psi = np.linspace(psi0, psi0 + 2 * np.pi, 120)
            edge_path = characteristic_r(m, path_psi)[:, 0 if below else 1]
            rG_path = m.critical_r(path_psi)
            along = rG_path + u_mid * (edge_path - rG_path)
            assert np.all(m.assembly_mode_label(psi0, path_r, 0.5) == label)
            assert np.all(m.assembly_mode_label(path_psi, along, 0.5) == label)


def _characteristic_mid_and_half_chord(m):
    """The printed characteristic curves of Section V at PSI: their middle r and half chord R."""
    centre, half_sq, _ = S.characteristic_curves()
    f = lamb(centre.subs(sub(m)), S.c, S.s)
    return f(np.cos(PSI), np.sin(PSI)), float(sp.sqrt(half_sq.subs(sub(m))))


@crosscheck("characteristic_curves")
def chk_characteristic_curves(m):
    mid, R = _characteristic_mid_and_half_chord(m)
    ours = np.sort(np.stack([mid - R, mid + R], -1), axis=-1)
    assert np.allclose(np.sort(m.characteristic_r(PSI), axis=-1), ours)
    D = deltoid_D(m)
    for k in range(2):
        pts = m.deltas(PSI, ours[:, k])
        assert np.abs(D(*pts.T)).max() < 1e-8 * np.abs(D(*(1.5 * pts.T))).max()


@crosscheck("labels_inside_outside")
def chk_labels_inside_outside(m):
    mid, R = _characteristic_mid_and_half_chord(m)
    rG = m.critical_r(PSI)
    assert np.all(np.abs(rG - mid) <= R + 1e-12)  # Gamma between the characteristic curves
    for r, inside in ((mid + 1.5 * R, False), (mid - 1.5 * R, False)):
        labels = m.assembly_mode_label(PSI, r, 0.6)
        assert np.all((labels > 0) == inside)
    r_in = (rG + mid + np.where(rG > mid, -R, R)) / 2  # strictly between Gamma and a characteristic curve
    ok = np.abs(r_in - rG) > 1e-3
    assert np.all(m.assembly_mode_label(PSI[ok], r_in[ok], 0.6) > 0)


@crosscheck("goal_values")
def chk_goal_values(m):
    rho = np.sqrt(paper_example().leg_lengths_squared(np.pi / 4, 1.1, 0.4))
    assert np.round(rho[0], 2) == 2.34 and np.round(rho[1], 2) == 1.12 and np.isclose(rho[1], rho[2])
    assert np.floor(np.sum(rho**2) * 100) / 100 == 7.99


@crosscheck("goal_deltas")
def chk_goal_deltas(m):
    assert np.allclose(np.round(paper_example().deltas(np.pi / 4, 1.1), 2), [-1.06, -1.06])


@crosscheck("path_planning_delta_definition")
def chk_path_planning_delta_definition(m):
    rho2 = paper_example().leg_lengths_squared(np.pi / 4, 1.1, 0.4)
    assert np.allclose(np.round((rho2[1:] - rho2[0]) / 4, 2), -1.06)  # the correction matches the figure
    assert not np.allclose(np.round(rho2[1:] - rho2[0], 2), -1.06)  # the formula as printed does not


@crosscheck("goal_label_zero")
def chk_goal_label_zero(m):
    assert paper_example().assembly_mode_label(np.pi / 4, 1.1, 0.4) == 0


@crosscheck("path_ends_at_goal")
def chk_path_ends_at_goal(m):
    ex = paper_example()
    goal = ex.leg_lengths_squared(np.pi / 4, 1.1, 0.4)
    gap = 8 - goal.sum()
    assert gap > 0.005  # the plan at nu = 8 does not end at the goal
    end = ex.leg_lengths_squared(np.pi / 4, 1.1, np.sqrt(0.16 + gap / 12))
    assert np.isclose(end.sum(), 8.0)
    assert np.allclose((end[1:] - end[0]) / 4, (goal[1:] - goal[0]) / 4)  # same (delta2, delta3)
    assert np.allclose(end - gap / 3, goal)  # the last segment along -(1, 1, 1) reaches the goal
    assert ex.assembly_mode_label(np.pi / 4, 1.1, np.sqrt(0.16 + gap / 12)) == 0


def test_every_claim_of_the_module_has_a_crosscheck():
    assert CLAIMS and set(CLAIMS) == set(CROSSCHECKS)


@pytest.mark.parametrize("name", CLAIMS)
def test_claim(name):
    check_claim(CROSSCHECKS, name)


def test_signs_are_decided_by_value_not_by_writing():
    """Issue 23: could_extract_minus_sign() reads how an expression is written (True for both
    b^2 - h^2 - 5d^2 and -b^2 + h^2). The claims now decide the two signs they need by value: the
    quartic part of D is an exact negative rational times a square, and -64 b^4 h^2 is shown < 0 by
    positive_when_admissible, which the two expressions above do not fool."""
    b, d, h, positive_when_admissible = D.b, D.d, D.h, D.positive_when_admissible
    for fooled in (b**2 - h**2 - 5 * d**2, -(b**2) + h**2):
        assert fooled.could_extract_minus_sign()
        assert not positive_when_admissible(-fooled) and not positive_when_admissible(fooled)
    assert positive_when_admissible(64 * b**4 * h**2)
    claims = S.claims_by_name()
    assert r"-4\," in claims["three_inside_one_outside"].detail
    assert claims["three_inside_one_outside"].method == "proof"
    assert claims["labels_inside_outside"].method == "proof"
