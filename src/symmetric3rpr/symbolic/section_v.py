r"""Claims of Section V (sorting assembly modes and motion planning): labels, characteristic curves, the example plan."""

from __future__ import annotations

import numpy as np
import sympy as sp

from ..assembly_modes import aspect_regions, assembly_mode_label, characteristic_r
from ..kinematics import Manipulator
from ..singularities import critical_r
from ._registry import claim, verdict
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

ADMISSIBLE = r"all $b > 0$, $h \ne 0$"
GOAL = "$b = 1$, $d = 0$, $h = 1$, the goal pose (the statement is about it)"
#: Geometries of the numeric label check: the paper's example and two others (d < 0 and d > b).
LABEL_GEOMETRIES = ((1.0, 0.0, 1.0), (1.5, -0.4, 0.8), (1.0, 1.3, -0.6))


@claim(
    "V",
    r"The motion $\rho_i^2 \mapsto \rho_i^2 + \lambda^2$ can be lifted in the workspace to a path with "
    r"$\psi$ and $r$ fixed and $g$ increasing to $g^2 + \lambda^2/4$; it never crosses $S_1$.",
    method="proof",
    scope=ADMISSIBLE,
    equation="4",
    weight="a slip of wording",
)
def lift_along_111():
    lam = sp.Symbol("lambda", real=True)
    legs = derived_leg_lengths()
    lifted = [L.subs(g, sp.sqrt(g**2 + lam**2 / 4)) for L in legs]
    lifts = all(sp.expand(Lf - L - lam**2) == 0 for Lf, L in zip(lifted, legs, strict=True))
    e2, e3 = derived_deltas()
    as_printed = all(sp.expand(L.subs(g, g**2 + lam**2 / 4) - L - lam**2) == 0 for L in legs)
    found = (
        r"Does not hold as printed: it is $g^2$ that increases to $g^2 + \lambda^2/4$. (4)-(6) at "
        r"$g = g^2 + \lambda^2/4$ do not equal $\rho_i^2 + \lambda^2$, while at "
        r"$(\psi, r, \sqrt{g^2 + \lambda^2/4})$ they do; $\delta_2, \delta_3$ do not change, and "
        r"$\det J = 512\,bh\,g\,(r_\Gamma - r)$ keeps its sign as $|g|$ grows, so no singularity is met. "
        r"**Corrected:** *$g$ increasing to $\sqrt{g^2 + \lambda^2/4}$* (or *$g^2$ increasing to "
        r"$g^2 + \lambda^2/4$*)."
    )
    return as_printed and lifts and not (e2.has(g) or e3.has(g)), found


@claim(
    "V",
    r"Crossing $S_2$ corresponds to the appearance of two new solutions to the DKP (one in each aspect).",
    method="proof",
    scope=ADMISSIBLE,
)
def new_solutions_one_in_each_aspect():
    full = derived_jacobian()[1]
    found = (
        r"When $\rho_1^2$ passes $4r^2$ the two solutions $\pm g$ appear (claim `g_two_opposite_solutions`); "
        r"$\det J = 512\,bh\,g\,(r_\Gamma - r)$ is odd in $g$, so they lie in opposite aspects."
    )
    return sp.expand(full.subs(g, -g) + full) == 0, found


@claim(
    "V",
    r"$(\nu, \delta_2, \delta_3)$ form a system of coordinates for the joint space; moving in the direction "
    r"$(1,1,1)$ increases $\nu$ keeping $\delta_2$ and $\delta_3$ fixed.",
    method="proof",
    scope="all geometries",
)
def nu_delta_coordinates():
    quarter = sp.Rational(1, 4)
    M = sp.Matrix([[1, 1, 1], [-quarter, quarter, 0], [-quarter, 0, quarter]])
    v = M * sp.Matrix([1, 1, 1])
    found = (
        rf"The linear map $\rho^2 \mapsto (\nu, \delta_2, \delta_3)$ has determinant ${tex(M.det())} \ne 0$ "
        rf"and sends $(1,1,1)$ to ${tex(tuple(v))}$."
    )
    return M.det() != 0 and list(v) == [3, 0, 0], found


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


@claim(
    "V",
    r"The situation in the section $\nu = k$ stabilizes for sufficiently large values of $k$: the section of "
    r"$S_2$ is a big oval surrounding the section of $S_1$, which is the deltoid $C$.",
    method="proof",
    scope=ADMISSIBLE + r" (asymptotically, $\nu \to \infty$)",
)
def s2_section_oval():
    nu_ok, E, curvature = _s2_section_limit()
    found = (
        r"At $g = 0$, $\nu = 12r^2 - 8r(b\cos\psi + d\cos\psi + h\sin\psi) + 4(b^2\cos^2\psi + (d\cos\psi + "
        r"h\sin\psi)^2)$; its larger root $r_+(\psi)$ (the smaller one is $-r_+(\psi + \pi)$, the same pose) "
        r"makes the section the closed curve $\psi \mapsto \Phi(\psi, r_+)$, $\psi \in [0, 2\pi)$. With "
        r"$\varepsilon = \nu^{-1/2}$, $\varepsilon\,\Phi(\psi, r_+)$ is analytic in $(\varepsilon, \psi)$ and "
        rf"tends to ${tex(tuple(E))}$, an ellipse about the origin, with $\det(E', E'') = {tex(curvature)} \ne 0$. "
        r"So for large $\nu$ the section is a convex closed curve (an oval) at distance of order "
        r"$\sqrt{\nu}$ from the origin, around the bounded curve $C$."
    )
    return nu_ok and sp.simplify(curvature - b * h / 3) == 0, found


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


@claim(
    "V",
    r"Inside the curve $C$ there are, in each aspect, three continuous solutions of the DKP and between $C$ "
    r"and the section of $S_2$ there is in the same aspect one continuous solution.",
    method="proof",
    scope=ADMISSIBLE + "; that the inside of $C$ is one region rests on `hypocycloid_condition` ($C$ is an "
    "affine image of the standard deltoid, a simple closed curve)",
)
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
    found = (
        rf"The quartic part of $D = \operatorname{{disc}}(9)$ is ${tex(ratio)}\,(h^2\delta_2^2 + "
        r"(d\delta_2 - b\delta_3)^2)^2$, negative off the origin (a sum of two squares, zero only at the "
        r"origin as $h \ne 0$), so $D < 0$ far from $C$: one real $(\psi, r)$. $D(\Phi(\psi, r)) = "
        r"-64b^4h^4(r - r_\Gamma)^2((r - m)^2 - R^2)$, with $-64b^4h^2 < 0$, is $> 0$ between the "
        r"characteristic curves. $C$ is an affine image of the standard deltoid (claim "
        r"`hypocycloid_condition`), a simple closed curve: its complement has two connected parts, and $D$ "
        r"vanishes on no other real point but finitely many, so it keeps its sign on each part: $D < 0$ "
        r"outside, $D > 0$ inside, where (9) has three real roots. Inside the section of $S_2$ "
        r"($\rho_1^2 > 4r^2$) each $(\psi, r)$ gives $\pm g$, one in each aspect ($\det J$ is odd in $g$), "
        r"and they vary continuously where $D \ne 0$."
    )
    return ok, found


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


@claim(
    "V",
    "In each aspect, all points in the same label form a connected region.",
    method="numeric",
    scope="$b = 1$, $d = 0$, $h = 1$ and $(b, d, h) = (1.5, -0.4, 0.8)$, $(1, 1.3, -0.6)$",
)
def labels_connected_regions():
    band = _band_gap()
    per_geometry = [_labels_of_regions(Manipulator(*geo)) for geo in LABEL_GEOMETRIES]
    ok = band and all(
        sorted(lab for lab, _ in regions) == [1, 2, 3] and all(const for _, const in regions)
        for out in per_geometry
        for regions in out.values()
    )
    found = (
        r"Proof of the shape: with $g > 0$ and $\psi$ over a full turn, an aspect is one side of $\Gamma$ in "
        r"the $(\psi, r)$ plane (times $g > 0$); $R^2 - (r_\Gamma - m)^2 = \cos^6\psi\,(13)^2/(16h^2) \ge 0$, so "
        r"$\Gamma$ stays between the characteristic curves and touches the one of that side at exactly three "
        r"angles per turn ($r_\Gamma - m$ changes sign under $\psi \mapsto \psi + \pi$). The side beyond the "
        r"characteristic curve (label 0) is connected; the band between it and $\Gamma$ is cut into three "
        r"regions. Numerically (floating point, package `assembly_modes`), on the three geometries the three "
        r"regions of each aspect carry the three labels 1, 2, 3 and the label is constant on a grid of each."
    )
    return ok, found


@claim(
    "V",
    r"The characteristic surfaces are cylinders with generatrix parallel to the $g$-axis over the two curves "
    r"$r = \frac{h(2d + b)\cos\psi + (h^2 + bd - d^2)\sin\psi}{4h} \pm "
    r"\frac{\sqrt{(h^2 + d^2)(h^2 + d^2 + b^2 - 2bd)}}{4h}$.",
    method="proof",
    scope=ADMISSIBLE,
)
def characteristic_curves():
    centre, half_sq, quotient = _characteristic()
    ok_c = vanishes_on_circle(centre - printed()["char_centre"])
    ok_r = sp.simplify(half_sq - printed()["char_half_sq"]) == 0
    ok_q = vanishes_on_circle(quotient.as_expr() + 64 * b**4 * h**2 * ((r - centre) ** 2 - half_sq))
    found = (
        r"$\Phi^{-1}(C)$ is $D(\Phi(\psi, r)) = 0$, a quartic in $r$; it is $h^2(r - r_\Gamma)^2$ times "
        rf"$-64b^4h^2((r - m)^2 - R^2)$, whose roots are $r = m(\psi) \pm R$ with $m = {tex(centre)}$ and "
        rf"$R^2 = {tex(half_sq)}$; independent of $g$, hence cylinders along the $g$-axis. For $h < 0$ the "
        r"printed $\pm\ldots/(4h)$ only swaps the two curves."
    )
    return ok_c and ok_r and ok_q, found


@claim(
    "V",
    r"The label 0 corresponds to points which are mapped outside the deltoid $C$ in the joint space, and the "
    "labels 1, 2, 3 to points which are mapped inside.",
    method="proof",
    scope=ADMISSIBLE,
)
def labels_inside_outside():
    found = (
        r"$D(\Phi(\psi, r)) = -64b^4h^4(r - r_\Gamma)^2((r - m)^2 - R^2)$, with $-64b^4h^2 < 0$ for every "
        r"$b > 0$, $h \ne 0$: $\Phi(\psi, r)$ is inside $C$ "
        r"($D > 0$) iff $|r - m| < R$, between the characteristic curves, and outside beyond them. $\Gamma$ "
        r"lies between them: $R^2 - (r_\Gamma - m)^2 = \cos^6\psi\,(13)^2/(16h^2) \ge 0$, touching one of "
        r"them exactly at the cusp angles."
    )
    return _band_gap() and _quotient_leads_negative(), found


@claim(
    "V",
    r"The goal position $\psi = \pi/4$, $r = 1.1$, $g = 0.4$ corresponds to $\rho_1 \approx 2.34$, "
    r"$\rho_2 = \rho_3 \approx 1.12$ and $\nu \approx 7.99$.",
    method="exact",
    scope=GOAL,
)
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
    found = (
        rf"$\rho^2 = {tex(rho_sq)} \approx ({float(rho_sq[0]):.4f}, {float(rho_sq[1]):.4f}, "
        rf"{float(rho_sq[2]):.4f})$; $\rho \approx ({vals[0]:.4f}, {vals[1]:.4f}, {vals[2]:.4f})$; "
        rf"$\nu = {tex(nu)} \approx {float(nu):.5f}$ (7.99 truncated, and rounded to two decimals)."
    )
    return ok, found


@claim("V", r"At the goal $\delta_2 \approx -1.06$, $\delta_3 \approx -1.06$.", method="exact", scope=GOAL)
def goal_deltas():
    dl, raw = example_goal()["deltas"], example_goal()["deltas_no_quarter"]
    found = (
        rf"With $\delta_i = (\rho_i^2 - \rho_1^2)/4$ (equations (7)-(8)): $\delta_2 = \delta_3 = {tex(dl[0])} "
        rf"\approx {float(dl[0]):.4f}$; without the factor $1/4$ they would be ${float(raw[0]):.4f}$."
    )
    return all(round(float(v), 2) == -1.06 for v in dl), found


@claim(
    "V",
    r"Keeping $\nu = 8$ constant, move in the plane $(\delta_2, \delta_3)$ from "
    r"$(\delta_2^0 = (\rho_2^0)^2 - (\rho_1^0)^2,\ \delta_3^0 = (\rho_3^0)^2 - (\rho_1^0)^2)$ to $(-1.06, -1.06)$.",
    method="exact",
    scope=GOAL,
    weight="a wrong formula",
)
def path_planning_delta_definition():
    dl, raw = example_goal()["deltas"], example_goal()["deltas_no_quarter"]
    found = (
        r"Does not hold as printed: the factor $1/4$ of the definition $\delta_i = (\rho_i^2 - \rho_1^2)/4$ "
        rf"is missing. The goal's $-1.06$ is ${float(dl[0]):.4f} = (\rho_2^2 - \rho_1^2)/4$, while "
        rf"$\rho_2^2 - \rho_1^2 = {float(raw[0]):.4f}$. **Corrected:** "
        r"$\delta_i^0 = ((\rho_i^0)^2 - (\rho_1^0)^2)/4$."
    )
    return all(round(float(v), 2) == -1.06 for v in raw), found


@claim(
    "V",
    r"The goal position is labelled 0 and mapped outside of the deltoid in the joint space.",
    method="exact",
    scope=GOAL,
)
def goal_label_zero():
    goal = example_goal()
    centre, half_sq, _ = _characteristic()
    at_goal = dict(zip((delta2, delta3), goal["deltas"], strict=True))
    Dg = sp.expand(deltoid_equation().as_expr().subs(EXAMPLE).subs(at_goal))
    cen = sp.expand(centre.subs(EXAMPLE).subs(goal["pose"]))
    beyond = sp.expand((goal["pose"][r] - cen) ** 2 - half_sq.subs(EXAMPLE))
    ok = bool(Dg.is_negative) and bool(beyond.is_positive)
    found = (
        rf"$D(\delta_2, \delta_3)$ at the goal is ${tex(sp.radsimp(Dg))} \approx {float(Dg):.4f} < 0$ (outside "
        rf"$C$: one $(\psi, r)$); $r = 1.1$ is outside the band $m \pm R = {float(cen):.4f} \pm "
        rf"{float(sp.sqrt(half_sq.subs(EXAMPLE))):.4f}$ of the characteristic curves at $\psi = \pi/4$."
    )
    return ok, found


@claim(
    "V",
    r"From a start with $\nu \le 7.99$: increase $\rho_i$ following $\rho_i = \sqrt{(\rho_i^0)^2 + t^2}$ "
    r"until $\nu = 8$, then keeping $\nu = 8$, move to $(-1.06, -1.06)$: a path to the goal position.",
    method="exact",
    scope=GOAL,
    weight="a rounding-level gap",
)
def path_ends_at_goal():
    goal = example_goal()
    gap_nu = 8 - goal["nu"]
    g_end = sp.sqrt(goal["pose"][g] ** 2 + gap_nu / 12)
    dl = goal["deltas"]
    found = (
        rf"Does not hold exactly: the goal has $\nu = {float(goal['nu']):.5f}$, not 8, so the plan ends at "
        rf"$(\nu, \delta_2, \delta_3) = (8, {float(dl[0]):.4f}, {float(dl[1]):.4f})$, the pose "
        rf"$(\pi/4, 1.1, {float(g_end):.5f})$ and not the goal. **Corrected:** add a last segment along "
        rf"$-(1,1,1)$ lowering $\nu$ by ${float(gap_nu):.5f}$ ($\psi$, $r$ fixed, $g$ from "
        rf"${float(g_end):.5f}$ to $0.4$, no singularity crossed), or work at the level $\nu = \nu_\mathrm{{goal}}$."
    )
    return bool(gap_nu == 0), found
