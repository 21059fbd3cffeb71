r"""Claims of Section II (alternative coordinates for the workspace): equations (1)-(10)."""

from __future__ import annotations

import sympy as sp

from ._registry import claim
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

ALL = "all $b, d, h$"
ADMISSIBLE = r"all $b > 0$, $h \ne 0$"


@claim(
    "II",
    r"$S$ is the orthogonal symmetry with respect to $(A_1A_2)$ followed by $R$; "
    r"$\varphi = 2\psi + \pi \pmod{2\pi}$, $x = 2(r\cos\psi - g\sin\psi)$, $y = 2(r\sin\psi + g\cos\psi)$.",
    method="proof",
    scope=ALL,
    equation="1",
)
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
    found = (
        r"The linear part of $S \circ \sigma$ is the rotation of angle $2\psi + \pi$; "
        r"$S(A_1) = (2(r\cos\psi - g\sin\psi),\ 2(r\sin\psi + g\cos\psi))$; $R$ maps the platform's own "
        r"coordinates $(0,0)$, $(b,0)$, $(d,-h)$ onto $S(A_i)$, so $B_i = S(A_i)$."
    )
    return ok_rot and ok_trans and ok_platform, found


@claim("II", r"Identification of $(-\pi/2, r, g)$ with $(\pi/2, -r, -g)$.", method="proof", scope=ALL)
def psi_identification():
    S = glide_reflection()
    flip = {c: -c, s: -s, r: -r, g: -g}
    same = all(sp.expand(e - e.xreplace(flip)) == 0 for A in ((0, 0), (1, 0), (0, 1)) for e in S(A))
    return same, (
        r"$(\psi + \pi, -r, -g)$ is the same glide reflection as $(\psi, r, g)$: the images of "
        r"three non-collinear points agree identically in $\psi$."
    )


@claim(
    "II",
    r"$\rho_1^2 = 4(r^2 + g^2)$, $\rho_2^2 = 4((b\cos\psi - r)^2 + g^2)$, "
    r"$\rho_3^2 = 4((d\cos\psi + h\sin\psi - r)^2 + g^2)$.",
    method="proof",
    scope=ALL,
    equation="4",
)
def leg_lengths():
    ok = [vanishes_on_circle(a - p) for a, p in zip(derived_leg_lengths(), printed()["rho"], strict=True)]
    found = (
        r"$\rho_i^2 = |S(A_i) - A_i|^2$ for the glide reflection $S = (\psi, r, g)$ equals the printed "
        r"(4), (5), (6) identically in $\psi$."
    )
    return all(ok), found


@claim(
    "II",
    r"$\delta_2 = -2b\cos(\psi)\,r + b^2\cos^2\psi$, $\delta_3 = (d\cos\psi + h\sin\psi)^2 - "
    r"2r(d\cos\psi + h\sin\psi)$; these depend only on $\psi$ and $r$, not on $g$.",
    method="proof",
    scope=ALL,
    equation="7",
)
def delta_formulas():
    e2, e3 = derived_deltas()
    ok = [vanishes_on_circle(a - p) for a, p in zip((e2, e3), printed()["delta"], strict=True)]
    indep = not (e2.has(g) or e3.has(g))
    found = (
        rf"$(\rho_i^2 - \rho_1^2)/4$ from (4)-(6): $\delta_2 = {tex(e2)}$, $\delta_3 = {tex(e3)}$ "
        r"(reduced modulo $c^2 + s^2 = 1$, with $c = \cos\psi$, $s = \sin\psi$), equal to (7), (8) and free of $g$."
    )
    return all(ok) and indep, found


@claim(
    "II",
    r"Eliminating $r$ between (7) and (8) and writing the result in $t = \tan\psi$ gives the cubic (9).",
    method="proof",
    scope=ALL,
    equation="9",
)
def cubic_in_tan_psi():
    cubic = derived_cubic()
    ratio = constant_ratio(cubic.as_expr(), printed()["cubic"], t, delta2, delta3)
    found = (
        r"The resultant in $r$ of (7) and (8), made homogeneous in $(\cos\psi, \sin\psi)$ and divided by "
        rf"$\cos^3\psi$, is $-2$ times {tex_inline_pieces(cubic.as_expr())}, which is the printed (9) "
        rf"(ratio ${tex(ratio)}$)."
    )
    return ratio == 1, found


@claim(
    "II",
    "Generically there are 3 or 1 real solutions, depending on the sign of the discriminant of the equation.",
    method="proof",
    scope=ADMISSIBLE,
    equation="9",
)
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
    found = (
        r"The discriminant $D(\delta_2, \delta_3)$ of (9) is a nonzero polynomial, so generically the roots "
        r"are simple; a real cubic has 3 real roots when $D > 0$ and 1 when $D < 0$, and each real root $t$ "
        r"gives one $\psi \in (-\pi/2, \pi/2)$ and one $r$ by (10). Both signs occur for every geometry: the "
        rf"quartic part of $D$ is ${tex(lead_ratio)}\,(h^2\delta_2^2 + (d\delta_2 - b\delta_3)^2)^2 \le 0$ "
        r"($D < 0$ far from $C$), and at $r = m(\psi)$, the mean of the characteristic curves, "
        rf"$D(\Phi(\psi, m)) = h^2 (m - r_\Gamma)^2 \cdot {tex(at_centre)} > 0$ away from $\Gamma$."
    )
    return bool(ok), found


@claim(
    "II",
    r"Compute $r$ from $\psi$ using (7): $r = \frac{1}{2}\left(b\cos\psi - \frac{\delta_2}{b\cos\psi}\right)$.",
    method="proof",
    scope=ADMISSIBLE,
    equation="10",
)
def r_from_psi():
    (r_sol,) = sp.solve(derived_deltas()[0] - delta2, r)
    return vanishes_on_circle(
        r_sol - printed()["r"]
    ), rf"Solving (7) for $r$ gives $r = {tex(sp.factor(r_sol))}$."


@claim(
    "II",
    r"Solve (4) for $g$. It has two real opposite solutions when $\rho_1^2 > 4r^2$.",
    method="proof",
    scope=ALL,
    equation="4",
)
def g_two_opposite_solutions():
    rho1 = sp.Symbol("rho_1^2", positive=True)
    g_sols = sp.solve(derived_leg_lengths()[0] - rho1, g)
    ok = (
        len(g_sols) == 2
        and sp.simplify(g_sols[0] + g_sols[1]) == 0
        and sp.simplify(g_sols[0] ** 2 - (rho1 - 4 * r**2) / 4) == 0
    )
    found = (
        rf"$g = \pm{tex(sp.sqrt((rho1 - 4 * r**2) / 4))}$: two opposite reals iff $\rho_1^2 > 4r^2$, "
        r"a double root $g = 0$ when $\rho_1^2 = 4r^2$."
    )
    return ok, found


@claim(
    "II",
    r"$\psi = \pm\pi/2$ ($t = \infty$) corresponds to the vanishing of the third degree term of (9), "
    r"which occurs when $\delta_2 = 0$.",
    method="proof",
    scope=ADMISSIBLE,
    equation="9",
)
def t_infinity_iff_delta2_zero():
    lc = derived_cubic().LC()
    at_half_pi = derived_deltas()[0].subs({c: 0, s: 1})
    found = (
        rf"The leading coefficient of (9) is ${tex(lc)}$ (zero iff $\delta_2 = 0$, since $h \ne 0$); at "
        rf"$\psi = \pi/2$, (7) gives $\delta_2 = {tex(at_half_pi)}$ for every $r$."
    )
    return sp.factor(lc) == delta2 * h and at_half_pi == 0, found


@claim(
    "II",
    r"For $\psi = \pi/2$ one can use (8) to compute $r$, which gives $r = (h^2 - \delta_3)/2h$.",
    method="proof",
    scope=ADMISSIBLE,
    equation="8",
)
def r_at_half_pi():
    (r_half,) = sp.solve(derived_deltas()[1].subs({c: 0, s: 1}) - delta3, r)
    return sp.simplify(
        r_half - (h**2 - delta3) / (2 * h)
    ) == 0, rf"(8) at $\psi = \pi/2$ gives $r = {tex(r_half)}$."
