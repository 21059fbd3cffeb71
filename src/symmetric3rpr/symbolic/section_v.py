r"""Claims of Section V (sorting assembly modes and motion planning): labels, characteristic curves, the example plan."""

from __future__ import annotations

import numpy as np
import sympy as sp

from ..assembly_modes import aspect_regions, assembly_mode_label, characteristic_r
from ..kinematics import Manipulator
from ..singularities import critical_r
from ._registry import claim, scope_names, verdict
from .derivations import (
    EXAMPLE,
    b,
    c,
    constant_ratio,
    d,
    delta2,
    delta3,
    deltoid_equation,
    derived_critical_r,
    derived_deltas,
    derived_jacobian,
    derived_leg_lengths,
    example_goal,
    g,
    h,
    homogenise,
    positive_when_admissible,
    printed,
    quartic_part,
    r,
    s,
    stationary_cubic,
    t,
    tex,
    vanishes_on_circle,
)
from .derivations import characteristic_curves as _characteristic

__getattr__ = scope_names("ADMISSIBLE", "GOAL")  # the scopes' words, now in claims.toml

#: Geometries of the numeric label check: the paper's example and two others (d < 0 and d > b).
LABEL_GEOMETRIES = ((1.0, 0.0, 1.0), (1.5, -0.4, 0.8), (1.0, 1.3, -0.6))


@claim
def lift_along_111():
    lam = sp.Symbol("lambda", real=True)
    legs = derived_leg_lengths()
    lifted = [L.subs(g, sp.sqrt(g**2 + lam**2 / 4)) for L in legs]
    lifts = all(sp.expand(Lf - L - lam**2) == 0 for Lf, L in zip(lifted, legs, strict=True))
    e2, e3 = derived_deltas()
    as_printed = all(sp.expand(L.subs(g, g**2 + lam**2 / 4) - L - lam**2) == 0 for L in legs)
    return as_printed and lifts and not (e2.has(g) or e3.has(g))


@claim
def new_solutions_one_in_each_aspect():
    full = derived_jacobian()[1]
    return sp.expand(full.subs(g, -g) + full) == 0


@claim
def nu_delta_coordinates():
    quarter = sp.Rational(1, 4)
    M = sp.Matrix([[1, 1, 1], [-quarter, quarter, 0], [-quarter, 0, quarter]])
    v = M * sp.Matrix([1, 1, 1])
    return M.det() != 0 and list(v) == [3, 0, 0], {"det": tex(M.det()), "image": tex(tuple(v))}


def _s2_section_limit():
    """eps * Phi(psi, r_+(psi)) on the section nu = 1/eps^2 of S2: (identity check, limit curve, its curvature det)."""
    psi, eps, x = sp.symbols("psi epsilon x", real=True)
    L, Q = b * c + d * c + h * s, b**2 * c**2 + (d * c + h * s) ** 2
    nu_eq = 12 * x**2 - 8 * L * eps * x + 4 * Q * eps**2 - 1  # nu(psi, r) = 1/eps^2 at g = 0, with x = eps r
    xr = (8 * L * eps + sp.sqrt(64 * L**2 * eps**2 - 192 * Q * eps**2 + 48)) / 24
    nu_ok = sp.expand(nu_eq.subs(x, xr)) == 0 and vanishes_on_circle(
        sp.expand(sum(derived_leg_lengths()).subs(g, 0) - (12 * r**2 - 8 * L * r + 4 * Q))
    )
    e2, e3 = derived_deltas()
    curve = [sp.expand(eps * e.subs(r, x / eps)).subs(x, xr).subs(eps, 0) for e in (e2, e3)]
    trig = {c: sp.cos(psi), s: sp.sin(psi)}
    E = [sp.simplify(e.subs(trig)) for e in curve]
    E1, E2 = [sp.diff(e, psi) for e in E], [sp.diff(e, psi, 2) for e in E]
    return nu_ok, E, sp.simplify(E1[0] * E2[1] - E1[1] * E2[0])


@claim
def s2_section_oval():
    nu_ok, E, curvature = _s2_section_limit()
    return nu_ok and sp.simplify(curvature - b * h / 3) == 0, {
        "limit": tex(tuple(E)),
        "curvature": tex(curvature),
    }


def _quartic_part_ratio():
    r"""The constant :math:`k` with quartic part of :math:`D` :math:`= k\,q^2`, :math:`q = h^2\delta_2^2 + (d\delta_2 - b\delta_3)^2`; None if none.

    :math:`q` is a sum of two squares, zero only at the origin when :math:`h \ne 0`: a negative
    :math:`k` makes the quartic part negative off the origin (a sign read from the value of an
    exact rational number, not from how an expression is written).
    """
    q = h**2 * delta2**2 + (d * delta2 - b * delta3) ** 2
    return constant_ratio(quartic_part(deltoid_equation()), q**2, delta2, delta3)


def _quotient_leads_negative():
    r"""Whether the leading coefficient of :math:`D(\Phi(\psi, r))/(h(r - r_\Gamma))^2` in :math:`r` is
    :math:`< 0` for every :math:`b > 0`, :math:`h \ne 0`: it is :math:`-64b^4h^2`, and its opposite is a
    positive constant times a power of :math:`b` and an even power of :math:`h`
    (:func:`~symmetric3rpr.symbolic.derivations.positive_when_admissible`)."""
    return positive_when_admissible(-_characteristic()[2].LC())


@claim
def three_inside_one_outside():
    ratio = _quartic_part_ratio()
    full = derived_jacobian()[1]
    jordan = verdict("hypocycloid_condition").holds
    ok = (
        ratio is not None
        and bool(ratio.is_negative)
        and _quotient_leads_negative()
        and jordan
        and sp.expand(full.subs(g, -g) + full) == 0
    )
    return ok, {"ratio": tex(ratio)}


def _band_gap():
    """R^2 - (r_Gamma - m)^2 in t, times 16 h^2, over cos^6: equal to (13)^2 iff Gamma stays in the band."""
    centre, half_sq, _ = _characteristic()
    gap = sp.expand(half_sq - (derived_critical_r() - centre) ** 2)
    gap_t = sp.factor(sp.expand(homogenise(gap * 16 * h**2, 6).subs(s, t * c) / c**6))
    return sp.expand(gap_t - stationary_cubic().as_expr() ** 2) == 0


def _labels_of_regions(m):
    """For each aspect, the labels of its three band regions, and whether the label is constant on a grid of each."""
    out = {}
    for region in aspect_regions(m):
        lo, hi = region["psi_range"]
        psi = np.linspace(lo, hi, 41)[1:-1]
        edge = characteristic_r(m, psi)[..., 0 if region["side"] == "below" else 1]
        rG = critical_r(m, psi)
        ok = True
        for frac in (0.1, 0.5, 0.9):
            labels = assembly_mode_label(m, psi, rG + frac * (edge - rG), 0.5)
            ok = ok and bool(np.all(labels == region["label"]))
        out.setdefault(region["aspect"], []).append((region["label"], ok))
    return out


@claim
def labels_connected_regions():
    band = _band_gap()
    per_geometry = [_labels_of_regions(Manipulator(*geo)) for geo in LABEL_GEOMETRIES]
    ok = band and all(
        sorted(lab for lab, _ in regions) == [1, 2, 3] and all(const for _, const in regions)
        for out in per_geometry
        for regions in out.values()
    )
    return ok


@claim
def characteristic_curves():
    centre, half_sq, quotient = _characteristic()
    ok_c = vanishes_on_circle(centre - printed()["char_centre"])
    ok_r = sp.simplify(half_sq - printed()["char_half_sq"]) == 0
    ok_q = vanishes_on_circle(quotient.as_expr() + 64 * b**4 * h**2 * ((r - centre) ** 2 - half_sq))
    return ok_c and ok_r and ok_q, {"centre": tex(centre), "half_sq": tex(half_sq)}


@claim
def labels_inside_outside():
    return _band_gap() and _quotient_leads_negative()


@claim
def goal_values():
    goal = example_goal()
    rho_sq, nu = goal["rho_sq"], goal["nu"]
    vals = [float(sp.sqrt(v)) for v in rho_sq]
    ok = (
        round(vals[0], 2) == 2.34
        and sp.simplify(rho_sq[1] - rho_sq[2]) == 0
        and round(vals[1], 2) == 1.12
        and int(float(nu) * 100) / 100 == 7.99
    )
    return ok, {
        "rho_sq": tex(rho_sq),
        "rho_sq_0": f"{float(rho_sq[0]):.4f}",
        "rho_sq_1": f"{float(rho_sq[1]):.4f}",
        "rho_sq_2": f"{float(rho_sq[2]):.4f}",
        "rho_0": f"{vals[0]:.4f}",
        "rho_1": f"{vals[1]:.4f}",
        "rho_2": f"{vals[2]:.4f}",
        "nu": tex(nu),
        "nu_approx": f"{float(nu):.5f}",
    }


@claim
def goal_deltas():
    dl, raw = example_goal()["deltas"], example_goal()["deltas_no_quarter"]
    return all(round(float(v), 2) == -1.06 for v in dl), {
        "delta": tex(dl[0]),
        "delta_approx": f"{float(dl[0]):.4f}",
        "raw_approx": f"{float(raw[0]):.4f}",
    }


@claim
def path_planning_delta_definition():
    dl, raw = example_goal()["deltas"], example_goal()["deltas_no_quarter"]
    return all(round(float(v), 2) == -1.06 for v in raw), {
        "delta_approx": f"{float(dl[0]):.4f}",
        "raw_approx": f"{float(raw[0]):.4f}",
    }


@claim
def goal_label_zero():
    goal = example_goal()
    centre, half_sq, _ = _characteristic()
    at_goal = dict(zip((delta2, delta3), goal["deltas"], strict=True))
    Dg = sp.expand(deltoid_equation().as_expr().subs(EXAMPLE).subs(at_goal))
    cen = sp.expand(centre.subs(EXAMPLE).subs(goal["pose"]))
    beyond = sp.expand((goal["pose"][r] - cen) ** 2 - half_sq.subs(EXAMPLE))
    ok = bool(Dg.is_negative) and bool(beyond.is_positive)
    return ok, {
        "d_goal": tex(sp.radsimp(Dg)),
        "d_goal_approx": f"{float(Dg):.4f}",
        "m": f"{float(cen):.4f}",
        "half_width": f"{float(sp.sqrt(half_sq.subs(EXAMPLE))):.4f}",
    }


@claim
def path_ends_at_goal():
    goal = example_goal()
    gap_nu = 8 - goal["nu"]
    g_end = sp.sqrt(goal["pose"][g] ** 2 + gap_nu / 12)
    dl = goal["deltas"]
    return bool(gap_nu == 0), {
        "nu_approx": f"{float(goal['nu']):.5f}",
        "delta2": f"{float(dl[0]):.4f}",
        "delta3": f"{float(dl[1]):.4f}",
        "g_end": f"{float(g_end):.5f}",
        "gap_nu": f"{float(gap_nu):.5f}",
    }
