r"""Claims of Section II (alternative coordinates for the workspace): equations (1)-(10)."""

from __future__ import annotations

import sympy as sp

from ._registry import claim, scope_names
from .derivations import (
    b,
    c,
    characteristic_curves,
    constant_ratio,
    d,
    delta2,
    delta3,
    deltoid_equation,
    derived_cubic,
    derived_deltas,
    derived_leg_lengths,
    g,
    glide_reflection,
    h,
    positive_when_admissible,
    printed,
    quartic_part,
    r,
    reduce_circle,
    s,
    t,
    tex,
    tex_inline_pieces,
    vanishes_on_circle,
)

__getattr__ = scope_names("ALL", "ADMISSIBLE")  # the scopes' words, now in claims.toml


@claim
def rigid_motion_relation():
    S = glide_reflection()
    lin = sp.Matrix.hstack(S((1, 0)) - S((0, 0)), S((0, 1)) - S((0, 0)))
    R_lin = lin * sp.diag(1, -1)
    cos_phi, sin_phi = -(c**2 - s**2), -2 * c * s  # cos, sin of 2 psi + pi
    rot = sp.Matrix([[cos_phi, -sin_phi], [sin_phi, cos_phi]])
    trans = S((0, 0))
    ok_rot = all(vanishes_on_circle(e) for e in (R_lin - rot))
    ok_trans = all(sp.expand(e) == 0 for e in trans - sp.Matrix([2 * (r * c - g * s), 2 * (r * s + g * c)]))
    platform = [R_lin * sp.Matrix(p) + trans for p in ((0, 0), (b, 0), (d, -h))]
    ok_platform = all(
        vanishes_on_circle(e)
        for p, A in zip(platform, ((0, 0), (b, 0), (d, h)), strict=True)
        for e in p - S(A)
    )
    return ok_rot and ok_trans and ok_platform


@claim
def psi_identification():
    S = glide_reflection()
    flip = {c: -c, s: -s, r: -r, g: -g}
    same = all(sp.expand(e - e.xreplace(flip)) == 0 for A in ((0, 0), (1, 0), (0, 1)) for e in S(A))
    return same


@claim
def leg_lengths():
    ok = [vanishes_on_circle(a - p) for a, p in zip(derived_leg_lengths(), printed()["rho"], strict=True)]
    return all(ok)


@claim
def delta_formulas():
    e2, e3 = derived_deltas()
    ok = [vanishes_on_circle(a - p) for a, p in zip((e2, e3), printed()["delta"], strict=True)]
    indep = not (e2.has(g) or e3.has(g))
    return all(ok) and indep, {"e2": tex(e2), "e3": tex(e3)}


@claim
def cubic_in_tan_psi():
    cubic = derived_cubic()
    ratio = constant_ratio(cubic.as_expr(), printed()["cubic"], t, delta2, delta3)
    return ratio == 1, {"cubic": tex_inline_pieces(cubic.as_expr()), "ratio": tex(ratio)}


@claim
def dkp_real_root_count():
    D = deltoid_equation()
    lead = quartic_part(D)
    q = h**2 * delta2**2 + (d * delta2 - b * delta3) ** 2
    lead_ratio = constant_ratio(lead, q**2, delta2, delta3)
    centre, _, quotient = characteristic_curves()
    at_centre = sp.factor(
        reduce_circle(quotient.as_expr().subs(r, centre))
    )  # D(Phi(psi, m)) / (h^2 (m - r_Gamma)^2)
    ok = (
        (not D.is_zero)
        and lead_ratio is not None
        and lead_ratio.is_negative
        and positive_when_admissible(at_centre)
    )
    return bool(ok), {"lead_ratio": tex(lead_ratio), "at_centre": tex(at_centre)}


@claim
def r_from_psi():
    (r_sol,) = sp.solve(derived_deltas()[0] - delta2, r)
    return vanishes_on_circle(r_sol - printed()["r"]), {"r_sol": tex(sp.factor(r_sol))}


@claim
def g_two_opposite_solutions():
    rho1 = sp.Symbol("rho_1^2", positive=True)
    g_sols = sp.solve(derived_leg_lengths()[0] - rho1, g)
    ok = (
        len(g_sols) == 2
        and sp.simplify(g_sols[0] + g_sols[1]) == 0
        and sp.simplify(g_sols[0] ** 2 - (rho1 - 4 * r**2) / 4) == 0
    )
    return ok, {"g_root": tex(sp.sqrt((rho1 - 4 * r**2) / 4))}


@claim
def t_infinity_iff_delta2_zero():
    lc = derived_cubic().LC()
    at_half_pi = derived_deltas()[0].subs({c: 0, s: 1})
    return sp.factor(lc) == delta2 * h and at_half_pi == 0, {"lc": tex(lc), "at_half_pi": tex(at_half_pi)}


@claim
def r_at_half_pi():
    (r_half,) = sp.solve(derived_deltas()[1].subs({c: 0, s: 1}) - delta3, r)
    return sp.simplify(r_half - (h**2 - delta3) / (2 * h)) == 0, {"r_half": tex(r_half)}
