r"""Claims of Section III (singularities): the surfaces S1, S2, the curve C and the example, equations (11)-(17)."""

from __future__ import annotations

import functools

import sympy as sp

from ._registry import claim
from .derivations import (
    EXAMPLE,
    b,
    c,
    composition_vanishes_on_circle,
    constant_ratio,
    d,
    delta2,
    delta3,
    deltoid_equation,
    derived_critical_r,
    derived_cubic,
    derived_deltas,
    derived_deltoid,
    derived_jacobian,
    derived_leg_lengths,
    even_to_t,
    g,
    h,
    positive_when_admissible,
    printed,
    r,
    s,
    s2_equation,
    t,
    tex,
    tex_inline_pieces,
    u0,
    vanishes_on_circle,
    vanishes_on_parameterisation,
)
from .derivations import stationary_cubic as _stationary

ALL = "all $b, d, h$"
ADMISSIBLE = r"all $b > 0$, $h \ne 0$"
GENERIC = r"all $b > 0$, $h \ne 0$ (over $\mathbb{Q}(b, d, h)$, i.e. for a generic geometry)"
PAPER_EXAMPLE = "$b = 1$, $d = 0$, $h = 1$ (the statement is about this example)"
SECOND_GEOMETRY = {b: sp.Rational(3, 2), d: sp.Rational(2, 5), h: sp.Rational(7, 4)}


@functools.lru_cache(maxsize=None)
def _jacobian_factorisations():
    """Whether det d(rho^2)/d(psi, r, g) = 512 b h g (r_Gamma - r) and det dPhi = 4 b h (r_Gamma - r)."""
    phi_det, full_det = derived_jacobian()
    rG = derived_critical_r()
    return vanishes_on_circle(full_det - 512 * b * h * g * (rG - r)), vanishes_on_circle(
        phi_det - 4 * b * h * (rG - r)
    )


@claim(
    "III-A",
    r"The singular surface in the joint space is the union of $S_1$ and $S_2$, corresponding to steps 1 "
    r"and 3 of the resolution of the DKP; $\Sigma_1$ is the set of $(\psi, r, g)$ with $(\psi, r)$ on $\Gamma$.",
    method="proof",
    scope=ADMISSIBLE,
)
def singular_set_factorisation():
    ok_full, ok_phi = _jacobian_factorisations()
    found = (
        r"$\det \partial(\rho_1^2, \rho_2^2, \rho_3^2)/\partial(\psi, r, g) = 512\,b h\, g\,(r_\Gamma(\psi) - r)$ "
        r"and $\det \partial\Phi/\partial(\psi, r) = 4 b h\,(r_\Gamma(\psi) - r)$: the critical set is "
        r"$\{g = 0\}$ (step 3) $\cup\ \Gamma \times \mathbb{R}_g$ (step 1)."
    )
    return ok_full and ok_phi, found


def _s1_witness():
    """A point of the cylinder over C in the joint space, off S1, for the example (exact)."""
    p2, p3 = (e.subs(EXAMPLE) for e in derived_deltoid())
    t0 = sp.Integer(-2)
    pt = (p2.subs(t, t0), p3.subs(t, t0))
    four_rG2 = even_to_t(4 * derived_critical_r() ** 2).subs(EXAMPLE).subs(t, t0)
    cub = sp.Poly(derived_cubic().as_expr().subs(EXAMPLE).subs({delta2: pt[0], delta3: pt[1]}), t)
    quo, rest = sp.div(cub, sp.Poly((t - t0) ** 2, t))
    t1 = sp.solve(quo.as_expr(), t)[0]
    four_r12 = sp.nsimplify(sp.expand(4 * ((1 / sp.sqrt(1 + t1**2) - pt[0] * sp.sqrt(1 + t1**2)) / 2) ** 2))
    level = (four_rG2 + four_r12) / 2
    rho_sq = (level, level + 4 * pt[0], level + 4 * pt[1])
    ok = rest.is_zero and four_r12 < level < four_rG2 and all(v > 0 for v in rho_sq)
    return ok, t0, pt, four_rG2, t1, four_r12, level, rho_sq


@claim(
    "III-A",
    r"The surface $S_1$ is the intersection of the actuated joint space with a cylinder having "
    r"generatrix parallel to $(1,1,1)$ and basis a curve $C$ in the plane $(\delta_2, \delta_3)$.",
    method="exact",
    scope="$b = 1$, $d = 0$, $h = 1$ (one exact counterexample)",
    weight="a slip of wording",
)
def s1_is_cylinder_in_joint_space():
    witness, t0, pt, four_rG2, t1, four_r12, level, rho_sq = _s1_witness()
    found = (
        r"Does not hold as stated: $S_1$ (the image of $\Sigma_1$) is only the part of that cylinder where "
        r"$\rho_1^2 \ge 4 r_\Gamma(\psi)^2$ at the tangency parameter $\psi$ of the point of $C$. Exact witness "
        rf"($b = h = 1$, $d = 0$): $t_0 = \tan\psi = {t0}$ gives the point ${tex(pt)}$ of $C$ with "
        rf"$4 r_\Gamma^2 = {tex(four_rG2)}$; at $\rho_1^2 = {tex(level)}$, i.e. $\rho^2 = {tex(rho_sq)}$, the "
        rf"double root $t_0$ of (9) has $g^2 < 0$, while the simple root $t_1 = {tex(t1)}$ has "
        rf"$4r^2 = {tex(four_r12)} < \rho_1^2$: the DKP has two real, nonsingular solutions there, so this "
        r"point of the cylinder and of the joint space is not on $S_1$. **Corrected:** $S_1 = \{(\rho_1^2, "
        r"\rho_1^2 + 4\delta_2, \rho_1^2 + 4\delta_3) : (\delta_2, \delta_3) = \Phi(\psi, r_\Gamma(\psi)),\ "
        r"\rho_1^2 \ge 4 r_\Gamma(\psi)^2\}$ (the paper itself later says *a part of a cylinder*, Section III-C)."
    )
    return not witness, found


@claim(
    "III-A",
    r"An equation for $C$ can be obtained as the discriminant of equation (9); it is a quartic.",
    method="proof",
    scope=GENERIC,
    equation="9",
)
def deltoid_equation_is_quartic():
    D = deltoid_equation()
    factors = sp.factor_list(D.as_expr(), delta2, delta3)[1]
    dd = derived_deltoid()
    on_curve = vanishes_on_parameterisation(D, dd)
    irreducible = len(factors) == 1 and factors[0][1] == 1
    found = (
        rf"$\operatorname{{disc}}_t(9)$ has total degree {D.total_degree()} in $(\delta_2, \delta_3)$, is "
        r"irreducible over $\mathbb{Q}(b, d, h)$ and vanishes identically on (12)."
    )
    return D.total_degree() == 4 and on_curve and irreducible, found


@claim(
    "III-A",
    r"The jacobian curve $\Gamma$ of $\Phi$: $r = \frac{\cos\psi}{h}\left((h^2 + bd - d^2)\cos\psi\sin\psi "
    r"+ (2d - b)h\cos^2\psi + (b - d)h\right)$.",
    method="proof",
    scope=ADMISSIBLE,
    equation="11",
)
def jacobian_curve():
    rG = derived_critical_r()
    found = rf"The root in $r$ of $\det \partial\Phi = 4bh(r_\Gamma - r)$ is $r_\Gamma = {tex(rG)}$, equal to (11)."
    return vanishes_on_circle(rG - printed()["critical_r"]), found


@claim("III-A", r"Observe that $r(\psi + \pi) = -r(\psi)$.", method="proof", scope=ADMISSIBLE, equation="11")
def critical_r_odd():
    rG = derived_critical_r()
    odd = sp.expand(rG.xreplace({c: -c, s: -s}) + rG) == 0
    return odd, (
        r"$r_\Gamma$ has only terms of degree 1 and 3 in $(\cos\psi, \sin\psi)$, which change sign "
        r"under $\psi \mapsto \psi + \pi$."
    )


@claim(
    "III-A",
    r"$C$ is the image of $\Gamma$ by $\Phi$ and can be parameterized by rational functions of "
    r"$t = \tan\psi$ as (12).",
    method="proof",
    scope=ADMISSIBLE,
    equation="12",
)
def deltoid_parameterisation():
    dd = derived_deltoid()
    ok = [sp.cancel(a - p) == 0 for a, p in zip(dd, printed()["deltoid"], strict=True)]
    return (
        all(ok),
        rf"$\Phi(\psi, r_\Gamma(\psi))$ in $t$: $\delta_2 = {tex(dd[0])}$, $\delta_3 = {tex(dd[1])}$, equal to (12).",
    )


@claim("III-A", r"So $C$ is indeed a rational quartic.", method="proof", scope=GENERIC, equation="12")
def rational_quartic():
    dd = derived_deltoid()
    nums = [sp.numer(sp.together(e)) for e in dd]
    den = sp.denom(sp.together(dd[0]))
    A = sp.expand(nums[0] * den.subs(t, u0) - nums[0].subs(t, u0) * den)
    B = sp.expand(nums[1] * den.subs(t, u0) - nums[1].subs(t, u0) * den)
    G = sp.factor(sp.gcd(A, B))
    proper = constant_ratio(G, t - u0, t, u0) is not None
    tdeg = max(sp.Poly(e, t).degree() for e in nums + [den])
    found = (
        rf"(12) has degree {tdeg} in $t$ and is proper: $\gcd_t$ of $P(t) - P(t_0)$ is ${tex(G)}$, so a generic "
        r"point of $C$ has one parameter and $C$ has degree 4; it satisfies the irreducible quartic "
        r"$\operatorname{disc}_t(9) = 0$ (claim `deltoid_equation_is_quartic`)."
    )
    return proper and tdeg == 4 and deltoid_equation().total_degree() == 4, found


@claim(
    "III-A",
    r"The stationary points of the parameterization correspond to the roots of the cubic (13).",
    method="proof",
    scope=ADMISSIBLE,
    equation="13",
)
def stationary_cubic():
    st = _stationary()
    ratio = constant_ratio(st.as_expr(), printed()["stationary"], t)
    dd = derived_deltoid()
    n2, n3 = (sp.factor(sp.numer(sp.together(sp.diff(e, t)))) for e in dd)
    found = (
        rf"The numerators of $d\delta_2/dt$ and $d\delta_3/dt$ are ${tex(n2)}$ and ${tex(n3)}$; their gcd is "
        rf"(13) (ratio ${tex(ratio)}$); the extra factor $(ht + d)$ of the second does not vanish the first."
    )
    return ratio == 1, found


@claim(
    "III-A",
    r"The discriminant $108(d^2 + h^2)^2((d - b)^2 + h^2)^2$ of this cubic equation is strictly positive.",
    method="proof",
    scope=ADMISSIBLE,
    equation="13",
)
def stationary_cubic_discriminant():
    disc13 = sp.factor(sp.discriminant(_stationary().as_expr(), t))
    ok = sp.expand(disc13 - printed()["stationary_disc"]) == 0 and positive_when_admissible(disc13)
    return ok, rf"$\operatorname{{disc}}_t(13) = {tex(disc13)}$, $> 0$ since $h \ne 0$."


def _inflection_wronskians():
    """det(P', P'') and det(P'', P''') of the parameterisation (12) in t."""
    dd = derived_deltoid()
    x1, y1 = (sp.diff(e, t) for e in dd)
    x2, y2 = (sp.diff(e, t) for e in (x1, y1))
    x3, y3 = (sp.diff(e, t) for e in (x2, y2))
    return sp.factor(sp.together(x1 * y2 - x2 * y1)), sp.numer(sp.together(x2 * y3 - x3 * y2))


def _cusp_at_infinity():
    """For b = 2d, the branch of (12) at t = infinity in u = -1/t: (P'(0), det(P''(0), P'''(0)))."""
    u = sp.Symbol("u")
    xu, yu = (sp.together(e.subs(d, b / 2).subs(t, -1 / u)) for e in derived_deltoid())
    first = [sp.simplify(sp.diff(e, u).subs(u, 0)) for e in (xu, yu)]
    (x2, y2), (x3, y3) = ([sp.diff(e, u, k).subs(u, 0) for e in (xu, yu)] for k in (2, 3))
    return first, sp.factor(x2 * y3 - x3 * y2)


@claim(
    "III-A",
    r"There are always three real roots and hence three real cusps on the curve $C$.",
    method="proof",
    scope=ADMISSIBLE + r" (for $b = 2d$ one cusp is at $t = \infty$)",
    equation="13",
)
def three_real_cusps():
    st = _stationary().as_expr()
    w23 = sp.expand(_inflection_wronskians()[1])
    res_ord = sp.factor(sp.resultant(st, w23, t))
    first, w_inf = _cusp_at_infinity()
    res_quad = sp.factor(sp.resultant(st.subs(d, b / 2), sp.expand(w23.subs(d, b / 2)), t))
    disc_ok = positive_when_admissible(sp.discriminant(st, t))
    ok = disc_ok and first == [0, 0] and w_inf != 0 and res_quad != 0
    found = (
        r"The discriminant of (13) is $> 0$: three distinct real roots. They are ordinary cusps: the "
        rf"resultant of (13) and $\det(P'', P''')$ is ${tex(res_ord)}$, nonzero unless $b = 2d$. For $b = 2d$, "
        rf"(13) has degree 2 (resultant with $\det(P'', P''')$: ${tex(res_quad)}$) and the third cusp is at "
        rf"$t = \infty$ ($\psi = \pi/2$): in $u = -1/t$, $P'(0) = 0$ and $\det(P'', P''') = {tex(w_inf)}$. So "
        r"*three real roots* holds projectively (for $b = 2d$ one root is $t = \infty$)."
    )
    return ok, found


@claim(
    "III-A",
    r"Transforming the equation to an equation in $\psi$, one obtains "
    r"$\tan 3\psi = \frac{d^2 - bd - h^2}{(b - 2d)h}$.",
    method="proof",
    scope=ADMISSIBLE,
    equation="14",
)
def cusp_angle_equation():
    ratio = _tan3psi_ratio()
    found = (
        r"With $\tan 3\psi = (3t - t^3)/(1 - 3t^2)$, the numerator of $\tan 3\psi - K$, "
        rf"$K = (d^2 - bd - h^2)/((b - 2d)h)$, is ${tex(ratio)}$ times (13); for $b = 2d$ both read "
        r"$\tan 3\psi = \infty$, i.e. $3\psi = \pi/2 \pmod \pi$."
    )
    return ratio is not None, found


@functools.lru_cache(maxsize=None)
def _tan3psi_ratio():
    """numer(tan 3psi - K) / (13), a nonzero constant or None."""
    tan3 = (3 * t - t**3) / (1 - 3 * t**2)
    lhs = sp.numer(sp.together(tan3 - printed()["tan3psi"]))
    return constant_ratio(sp.expand(lhs), _stationary().as_expr(), t)


def _singular_points(geo):
    """Number of affine singular points of C (Groebner basis of D and its gradient), and whether the cusps are among them."""
    D = deltoid_equation().as_expr().subs(geo)
    polys = list(sp.groebner([D, sp.diff(D, delta2), sp.diff(D, delta3)], delta2, delta3, order="lex").exprs)
    last = polys[-1]
    n_pts = sp.degree(sp.sqf_part(last), delta3)
    linear = len(polys) == 2 and sp.degree(polys[0], delta2) == 1
    d3 = derived_deltoid()[1].subs(geo)
    num = sp.numer(sp.together(last.subs(delta3, d3)))
    cusps_sing = sp.rem(sp.expand(num), sp.expand(_stationary().as_expr().subs(geo)), t) == 0
    return linear and n_pts, cusps_sing


@claim(
    "III-A",
    r"The curve $C$ has no other singular point than the three cusps (a rational quartic may have only "
    "up to three singular points).",
    method="exact",
    scope=r"$b = 1$, $d = 0$, $h = 1$ and $(b, d, h) = (3/2, 2/5, 7/4)$",
)
def only_three_singular_points():
    counts = [_singular_points(geo) for geo in (EXAMPLE, SECOND_GEOMETRY)]
    D = deltoid_equation()
    f3 = sum(coef * delta2**i * delta3**j for (i, j), coef in D.terms() if i + j == 3)
    q = h**2 * delta2**2 + (d * delta2 - b * delta3) ** 2
    res_inf = sp.factor(sp.resultant(q.subs(delta3, 1), sp.expand(f3.subs(delta3, 1)), delta2))
    ok = all(n == 3 and cusps for n, cusps in counts) and res_inf != 0
    found = (
        r"An irreducible plane quartic has at most 3 singular points (genus $0 = 3 - \sum$ of the "
        r"$\delta$-invariants), and $C$ has 3 cusps. Computed exactly on the two geometries: the lex Gröbner "
        r"basis of $D$, $\partial D/\partial\delta_2$, $\partial D/\partial\delta_3$ has "
        f"{' and '.join(str(n) for n, _ in counts)} affine (complex) points, the three cusps; the two points "
        rf"at infinity are smooth (resultant ${tex(res_inf)} \ne 0$, for every geometry)."
    )
    return ok, found


@claim(
    "III-A",
    r"The curve $C$ always has the shape of a deltoid, i.e. a closed curve with three cusps connected "
    "by arcs concave to the exterior.",
    method="proof",
    scope=ADMISSIBLE,
)
def deltoid_shape():
    w12 = _inflection_wronskians()[0]
    ratio = constant_ratio(w12, 4 * b * _stationary().as_expr() ** 2 / (h * (1 + t**2) ** 6), t)
    found = (
        rf"$\det(P', P'') =$ {tex_inline_pieces(w12)} $= 4b\,(13)^2/(h(1 + t^2)^6)$: it vanishes only at "
        r"the cusps, so the "
        r"three arcs have no inflection point and all turn the same way (the sign of $b/h$); $C$ is closed "
        r"(period $\pi$ in $\psi$) with three cusps."
    )
    return ratio == 1, found


@claim(
    "III-B",
    r"The second critical surface $\Sigma_2$ in the workspace is simply given by $g = 0$; so it is "
    "independent of the geometry of the manipulator.",
    method="proof",
    scope=ADMISSIBLE,
)
def sigma2_is_g_zero():
    return _jacobian_factorisations()[0], (
        r"The factor $g$ of $\det \partial(\rho^2)/\partial(\psi, r, g) = "
        r"512\,bh\,g\,(r_\Gamma - r)$ does not involve $b, d, h$."
    )


def _s2_quadric():
    """(15)-(17) with psi eliminated: the quadratic form in (U, W) = (rho1 - rho2, rho1 - rho3), and its determinant."""
    R1, R2, R3, U, W = sp.symbols("rho1 rho2 rho3 U W")
    cc = (R1 - R2) / (2 * b)
    ss = ((R1 - R3) - d * (R1 - R2) / b) / (2 * h)
    rho_c = (2 * r, 2 * (r - b * c), 2 * (r - d * c - h * s))
    on = vanishes_on_circle(sp.expand(cc**2 + ss**2 - 1).subs({R1: rho_c[0], R2: rho_c[1], R3: rho_c[2]}))
    q_uw = sp.expand(sp.expand(cc**2 + ss**2).subs({R2: R1 - U, R3: R1 - W}))
    det2 = sp.factor(q_uw.coeff(U, 2) * q_uw.coeff(W, 2) - (q_uw.coeff(U, 1).coeff(W, 1) / 2) ** 2)
    definite = (
        not q_uw.has(R1) and positive_when_admissible(q_uw.coeff(U, 2)) and positive_when_admissible(det2)
    )
    return rho_c, q_uw, det2, on and definite


@claim(
    "III-B",
    r"$S_2$ is the image of the elliptic cylinder $\rho_1 = 2r$, $\rho_2 = 2(r - b\cos\psi)$, "
    r"$\rho_3 = 2(r - d\cos\psi - h\sin\psi)$ by $(\rho_1, \rho_2, \rho_3) \mapsto (\rho_1^2, \rho_2^2, \rho_3^2)$.",
    method="proof",
    scope=ADMISSIBLE,
    equation="15",
)
def s2_elliptic_cylinder():
    rho_c, q_uw, det2, ok_ell = _s2_quadric()
    legs = derived_leg_lengths()
    ok_sq = all(vanishes_on_circle(p**2 - L.subs(g, 0)) for p, L in zip(rho_c, legs, strict=True))
    found = (
        r"The squares of (15)-(17) are (4)-(6) at $g = 0$. Eliminating $\psi$ ($\cos\psi = U/(2b)$, "
        r"$\sin\psi = (W - dU/b)/(2h)$ with $U = \rho_1 - \rho_2$, $W = \rho_1 - \rho_3$), the surface is "
        rf"${tex(q_uw)} = 1$, a positive definite quadratic form in $(U, W)$ (determinant ${tex(det2)} > 0$): "
        r"an elliptic cylinder with generatrix $(1, 1, 1)$."
    )
    return ok_sq and ok_ell, found


@claim(
    "III-B",
    r"$\rho_1^2 = \delta_2^2 (1 + t^2)/b^2 - 2\delta_2 + b^2/(1 + t^2)$, the expression for $4r^2$ "
    "derived from (10).",
    method="proof",
    scope=ADMISSIBLE,
    equation="10",
)
def four_r_squared():
    four = sp.together(sp.expand(4 * printed()["r"] ** 2).subs(c, 1 / sp.sqrt(1 + t**2)))
    found = rf"$4r^2$ from (10) with $\cos^2\psi = 1/(1 + t^2)$ is ${tex(sp.factor(four))}$, equal to the printed."
    return sp.cancel(four - printed()["four_r2"]) == 0, found


@claim(
    "III-B",
    r"The implicit equation of $S_2$ obtained by eliminating $t$ between (9) and the expression of "
    r"$4r^2$ is a quartic equation in $\rho_1^2, \rho_2^2, \rho_3^2$.",
    method="proof",
    scope=ADMISSIBLE,
)
def s2_implicit_quartic():
    Q = s2_equation()
    legs = derived_leg_lengths()
    on = composition_vanishes_on_circle(Q, [L.subs(g, 0) for L in legs])  # Q(rho^2 at g = 0) = 0
    found = (
        rf"The resultant is $\delta_2^2$ times a polynomial of total degree {Q.total_degree()} in "
        rf"$(\rho_1^2, \rho_2^2, \rho_3^2)$ ({len(Q.terms())} terms) that vanishes on $S_2$; the factor "
        r"$\delta_2^2$ comes from the root $t = \infty$ of (9) when $\delta_2 = 0$."
    )
    return Q.total_degree() == 4 and on, found


@claim(
    "III-C",
    r"For $b = 1$, $h = 1$, $d = 0$ the curve $C$ is a hypocycloid with three cusps (a deltoid) "
    r"inscribed in the circle with center $(1/4, 1/4)$ and radius $\sqrt{9/8}$.",
    method="exact",
    scope=PAPER_EXAMPLE,
    equation="12",
)
def example_hypocycloid():
    w = sp.Symbol("w")
    e2, e3 = derived_deltas()
    zc = (e2 + sp.I * e3).subs(EXAMPLE).subs(r, derived_critical_r().subs(EXAMPLE))
    z = (
        sp.expand(
            sp.expand(zc.subs({c: (w + 1 / w) / 2, s: (w - 1 / w) / (2 * sp.I)}) - (1 + sp.I) / 4) * w**2
        )
        / w**2
    )
    exps = sorted((k[0] - 2, v) for k, v in sp.Poly(sp.expand(z * w**2), w).terms())
    big, small = (sp.Abs(v) for _, v in exps)
    ok = (
        [e for e, _ in exps] == [-2, 4]
        and sp.simplify(big - 2 * small) == 0
        and sp.simplify((big + small) ** 2 - sp.Rational(9, 8)) == 0
    )
    found = (
        rf"With $w = e^{{i\psi}}$, $\delta_2 + i\delta_3 - (1/4 + i/4) = {tex(sp.expand(z))}$: in $u = w^{{-2}}$ "
        r"this is $Au + Bu^{-2}$ with $|A| = 2|B| = \sqrt{2}/2$, a hypocycloid with three cusps (rolling "
        rf"radius $\sqrt 2/4$), inscribed in the circle of radius $|A| + |B| = {tex(sp.nsimplify(big + small))} "
        r"= \sqrt{9/8}$ centred at $(1/4, 1/4)$, which it touches at the cusps."
    )
    return ok, found


@functools.lru_cache(maxsize=None)
def _fourier_on_gamma():
    """delta2 + i delta3 along Gamma as a Laurent polynomial in x = e^{i psi}: {k: coefficient of e^{ik psi}}."""
    x = sp.Symbol("x")
    e2, e3 = derived_deltas()
    z = (e2 + sp.I * e3).subs(r, derived_critical_r()).subs({c: (x + 1 / x) / 2, s: (x - 1 / x) / (2 * sp.I)})
    laurent = sp.Poly(sp.expand(sp.expand(z) * x**4), x)
    return {k - 4: sp.factor(a) for (k,), a in laurent.terms()}


def _affine_deltoid(P, Q, R, S):
    """Whether P e^{iT} + Q e^{-iT} + R e^{2iT} + S e^{-2iT} is A(D(T + tau)), D = 2 e^{iT} + e^{-2iT}.

    A(w) = (P conj(kappa) w + Q kappa conj(w)) / 2 with kappa = e^{i tau} a cube root of -conj(omega)/omega,
    omega = (d + ih)(b - d - ih): the difference, a Laurent polynomial in e^{iT} and kappa (conj(kappa) = 1/kappa),
    must vanish modulo kappa^3 omega + conj(omega). Returns (omega, whether the two identities hold, that).
    """
    omega = (d + sp.I * h) * (b - d - sp.I * h)
    identities = (
        sp.expand(P * omega + 2 * S * sp.conjugate(omega)) == 0
        and sp.expand(Q * sp.conjugate(omega) + 2 * R * omega) == 0
    )
    kappa, e = sp.symbols("kappa e")  # kappa = e^{i tau}, e = e^{iT}
    Pa, Qa = P / kappa, Q * kappa
    image = Pa * kappa * e + Qa / (kappa * e) + (Pa / (kappa * e) ** 2 + Qa * (kappa * e) ** 2) / 2
    diff = sp.numer(sp.together(image - (P * e + Q / e + R * e**2 + S / e**2)))
    rest = sp.rem(sp.expand(diff), sp.expand(kappa**3 * omega + sp.conjugate(omega)), kappa)
    return omega, identities and sp.expand(rest) == 0


def _equilateral_gap():
    """Sum over the sides of (s_k - s_{k+1})^2, s_k the squared sides of the triangle (3/2)(P w^k + Q w^-k), w^3 = 1."""
    p1, p2, q1, q2 = sp.symbols("p1 p2 q1 q2", real=True)
    P, Q = p1 + sp.I * p2, q1 + sp.I * q2
    w = sp.exp(2 * sp.pi * sp.I / 3)
    v = [sp.Rational(3, 2) * (P * w**k + Q * w ** (-k)) for k in range(3)]
    sides = [sp.expand(sp.expand_complex(sp.Abs(v[k] - v[(k + 1) % 3]) ** 2)) for k in range(3)]
    gap = sp.factor(sp.expand(sum((sides[k] - sides[(k + 1) % 3]) ** 2 for k in range(3))))
    return gap, sp.factor(gap / ((p1**2 + p2**2) * (q1**2 + q2**2)))


@claim(
    "III-C",
    r"$C$ is a hypocycloid with three cusps (a deltoid up to a similarity) exactly when $d = 0$ and "
    r"$|h| = b$. (Stated by this book, not by the paper, which shows the example $b = h = 1$, $d = 0$.)",
    method="proof",
    scope=ADMISSIBLE,
    equation="12",
    stated_by="book",
)
def hypocycloid_condition():
    a = _fourier_on_gamma()
    c0, P, Q, R, S = (a[k] for k in (0, 2, -2, 4, -4))
    omega, affine = _affine_deltoid(P, Q, R, S)
    _, gap_ratio = _equilateral_gap()
    P2, Q2 = (sp.factor(sp.expand(coef * sp.conjugate(coef))) for coef in (P, Q))
    common = (d**2 + h**2) * ((b - d) ** 2 + h**2) / (16 * h**2)
    split = (
        sp.expand(P2 - common * ((b - h) ** 2 + d**2)) == 0
        and sp.expand(Q2 - common * ((b + h) ** 2 + d**2)) == 0
    )
    nondegenerate = sp.expand(P2 - Q2 + 4 * b * h * common) == 0 and positive_when_admissible(common)
    ok = (
        sorted(a) == [-4, -2, 0, 2, 4]
        and affine
        and gap_ratio.is_number
        and gap_ratio > 0
        and split
        and nondegenerate
    )
    found = (
        r"Along $\Gamma$, with $T = 2\psi$, $\delta_2 + i\delta_3 = c_0 + Pe^{iT} + Qe^{-iT} + Re^{2iT} + "
        rf"Se^{{-2iT}}$, $P = {tex(P)}$, $Q = {tex(Q)}$, $R = {tex(R)}$, $S = {tex(S)}$. With "
        rf"$\omega = {tex(omega)}$, $P\omega + 2S\bar\omega = 0$ and $Q\bar\omega + 2R\omega = 0$ identically, "
        r"so $C = c_0 + A(D)$ with $D(T) = 2e^{iT} + e^{-2iT}$ the standard deltoid, $A(w) = (P\bar\kappa w + "
        r"Q\kappa\bar w)/2$ and $\kappa^3 = -\bar\omega/\omega$: $C$ is always an affine image of a deltoid. "
        r"With $m = (d^2 + h^2)((b - d)^2 + h^2)/(16h^2) > 0$, $|P|^2 = m\,((b - h)^2 + d^2)$, "
        r"$|Q|^2 = m\,((b + h)^2 + d^2)$ and $|P|^2 - |Q|^2 = -4bh\,m \ne 0$, so $A$ is invertible and the "
        r"cusps of $C$ are "
        r"the images $c_0 + \tfrac32(P\bar\kappa\,\epsilon^k + Q\kappa\,\epsilon^{-k})$, $\epsilon = "
        r"e^{2i\pi/3}$, of those of $D$. Their squared sides $s_k$ satisfy $\sum_k (s_k - s_{k+1})^2 = "
        rf"{tex(gap_ratio)}\,|P|^2|Q|^2$: they form an equilateral triangle, as the cusps of a hypocycloid must, "
        r"iff $PQ = 0$, and then $A$ is a similarity and $C$ a hypocycloid. By the sums of squares above, "
        r"$P = 0$ iff $d = 0$ and $h = b$, and $Q = 0$ iff $d = 0$ and $h = -b$."
    )
    return ok, found


@claim(
    "III-C",
    r"The three cusps on $C$ correspond to the values $-5\pi/12$, $-\pi/12$, $\pi/4$ of $\psi$.",
    method="exact",
    scope=PAPER_EXAMPLE,
    equation="14",
)
def example_cusp_angles():
    st_ex = _stationary().as_expr().subs(EXAMPLE)
    vals = [sp.simplify(st_ex.subs(t, sp.tan(a))) for a in (-5 * sp.pi / 12, -sp.pi / 12, sp.pi / 4)]
    found = (
        rf"(13) for the example is ${tex(st_ex)}$; it vanishes at $t = \tan(-5\pi/12)$, $\tan(-\pi/12)$, "
        r"$\tan(\pi/4)$, which are therefore its three roots."
    )
    return all(v == 0 for v in vals) and sp.degree(st_ex, t) == 3, found


@claim(
    "III-C",
    r"The critical surface $\Sigma_1$ is parameterized by "
    r"$(\psi,\ -\cos\psi\,(-1 - \sin\psi\cos\psi + \cos^2\psi),\ g)$.",
    method="exact",
    scope=PAPER_EXAMPLE,
    equation="11",
)
def example_sigma1_parameterisation():
    rG_ex = derived_critical_r().subs(EXAMPLE)
    return vanishes_on_circle(
        rG_ex - printed()["sigma1_example"]
    ), rf"$r_\Gamma$ for $b = h = 1$, $d = 0$: ${tex(rG_ex)}$."


@claim(
    "III-C",
    r"The choice of coordinates made here *straightens* the critical surfaces. Read precisely: in "
    r"$(\psi, r, g)$, $\Sigma_1$ is the cylinder $\Gamma \times \mathbb{R}_g$ over a curve of the $(\psi, r)$ "
    r"plane and $\Sigma_2$ is the plane $g = 0$; in $(\nu, \delta_2, \delta_3)$ the cylinder carrying $S_1$ is "
    r"$C \times \mathbb{R}_\nu$.",
    method="proof",
    scope=ADMISSIBLE,
)
def coordinates_straighten_surfaces():
    ok_full, _ = _jacobian_factorisations()
    rG = derived_critical_r()
    e2, e3 = derived_deltas()
    free = not rG.has(g) and not (e2.has(g) or e3.has(g))
    found = (
        r"$\det J = 512\,bh\,g\,(r_\Gamma(\psi) - r)$ with $r_\Gamma$ free of $g$: $\Sigma_1 = \{r = "
        r"r_\Gamma(\psi)\}$ is a cylinder along the $g$-axis and $\Sigma_2 = \{g = 0\}$ a plane; $(\delta_2, "
        r"\delta_3) = \Phi(\psi, r)$ is free of $g$, so $S_1$ lies on $\{(\delta_2, \delta_3) \in C\}$, a "
        r"cylinder along the $\nu$-axis. (*Straightens* is a comparison with the coordinates of Wenger and "
        r"Chablat; only this reading is decided.)"
    )
    return ok_full and free, found
