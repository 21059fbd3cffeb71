r"""Claims of Section III (singularities): the surfaces S1, S2, the curve C and the example, equations (11)-(17)."""

from __future__ import annotations

import functools

import sympy as sp

from ._registry import claim, scope_names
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

__getattr__ = scope_names(
    "ALL", "ADMISSIBLE", "GENERIC", "PAPER_EXAMPLE"
)  # the scopes' words, now in claims.toml

SECOND_GEOMETRY = {b: sp.Rational(3, 2), d: sp.Rational(2, 5), h: sp.Rational(7, 4)}


@functools.lru_cache(maxsize=None)
def _jacobian_factorisations():
    """Whether det d(rho^2)/d(psi, r, g) = 512 b h g (r_Gamma - r) and det dPhi = 4 b h (r_Gamma - r)."""
    phi_det, full_det = derived_jacobian()
    rG = derived_critical_r()
    return vanishes_on_circle(full_det - 512 * b * h * g * (rG - r)), vanishes_on_circle(
        phi_det - 4 * b * h * (rG - r)
    )


@claim
def singular_set_factorisation():
    ok_full, ok_phi = _jacobian_factorisations()
    return ok_full and ok_phi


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


@claim
def s1_is_cylinder_in_joint_space():
    witness, t0, pt, four_rG2, t1, four_r12, level, rho_sq = _s1_witness()
    return not witness, {
        "t0": str(t0),
        "pt": tex(pt),
        "four_r_gamma_sq": tex(four_rG2),
        "level": tex(level),
        "rho_sq": tex(rho_sq),
        "t1": tex(t1),
        "four_r1_sq": tex(four_r12),
    }


@claim
def deltoid_equation_is_quartic():
    D = deltoid_equation()
    factors = sp.factor_list(D.as_expr(), delta2, delta3)[1]
    dd = derived_deltoid()
    on_curve = vanishes_on_parameterisation(D, dd)
    irreducible = len(factors) == 1 and factors[0][1] == 1
    return D.total_degree() == 4 and on_curve and irreducible, {"degree": str(D.total_degree())}


@claim
def jacobian_curve():
    rG = derived_critical_r()
    return vanishes_on_circle(rG - printed()["critical_r"]), {"r_gamma": tex(rG)}


@claim
def critical_r_odd():
    rG = derived_critical_r()
    odd = sp.expand(rG.xreplace({c: -c, s: -s}) + rG) == 0
    return odd


@claim
def deltoid_parameterisation():
    dd = derived_deltoid()
    ok = [sp.cancel(a - p) == 0 for a, p in zip(dd, printed()["deltoid"], strict=True)]
    return all(ok), {"delta2": tex(dd[0]), "delta3": tex(dd[1])}


@claim
def rational_quartic():
    dd = derived_deltoid()
    nums = [sp.numer(sp.together(e)) for e in dd]
    den = sp.denom(sp.together(dd[0]))
    A = sp.expand(nums[0] * den.subs(t, u0) - nums[0].subs(t, u0) * den)
    B = sp.expand(nums[1] * den.subs(t, u0) - nums[1].subs(t, u0) * den)
    G = sp.gcd(A, B)
    G = sp.factor(sp.cancel(G / sp.Poly(G, t).LC()))  # monic in t: the same text whatever sign sympy picks
    proper = constant_ratio(G, t - u0, t, u0) is not None
    tdeg = max(sp.Poly(e, t).degree() for e in nums + [den])
    return proper and tdeg == 4 and deltoid_equation().total_degree() == 4, {
        "degree": str(tdeg),
        "gcd": tex(G),
    }


@claim
def stationary_cubic():
    st = _stationary()
    ratio = constant_ratio(st.as_expr(), printed()["stationary"], t)
    dd = derived_deltoid()
    n2, n3 = (sp.factor(sp.numer(sp.together(sp.diff(e, t)))) for e in dd)
    return ratio == 1, {"n2": tex(n2), "n3": tex(n3), "ratio": tex(ratio)}


@claim
def stationary_cubic_discriminant():
    disc13 = sp.factor(sp.discriminant(_stationary().as_expr(), t))
    ok = sp.expand(disc13 - printed()["stationary_disc"]) == 0 and positive_when_admissible(disc13)
    return ok, {"disc13": tex(disc13)}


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


@claim
def three_real_cusps():
    st = _stationary().as_expr()
    w23 = sp.expand(_inflection_wronskians()[1])
    res_ord = sp.factor(sp.resultant(st, w23, t))
    first, w_inf = _cusp_at_infinity()
    res_quad = sp.factor(sp.resultant(st.subs(d, b / 2), sp.expand(w23.subs(d, b / 2)), t))
    disc_ok = positive_when_admissible(sp.discriminant(st, t))
    ok = disc_ok and first == [0, 0] and w_inf != 0 and res_quad != 0
    return ok, {"res_ord": tex(res_ord), "res_quad": tex(res_quad), "w_inf": tex(w_inf)}


@claim
def cusp_angle_equation():
    ratio = _tan3psi_ratio()
    return ratio is not None, {"ratio": tex(ratio)}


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


@claim
def only_three_singular_points():
    counts = [_singular_points(geo) for geo in (EXAMPLE, SECOND_GEOMETRY)]
    D = deltoid_equation()
    f3 = sum(coef * delta2**i * delta3**j for (i, j), coef in D.terms() if i + j == 3)
    q = h**2 * delta2**2 + (d * delta2 - b * delta3) ** 2
    res_inf = sp.factor(sp.resultant(q.subs(delta3, 1), sp.expand(f3.subs(delta3, 1)), delta2))
    ok = all(n == 3 and cusps for n, cusps in counts) and res_inf != 0
    return ok, {"counts": " and ".join((str(n) for n, _ in counts)), "res_inf": tex(res_inf)}


@claim
def deltoid_shape():
    w12 = _inflection_wronskians()[0]
    ratio = constant_ratio(w12, 4 * b * _stationary().as_expr() ** 2 / (h * (1 + t**2) ** 6), t)
    return ratio == 1, {"wronskian": tex_inline_pieces(w12)}


@claim
def sigma2_is_g_zero():
    return _jacobian_factorisations()[0]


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


@claim
def s2_elliptic_cylinder():
    rho_c, q_uw, det2, ok_ell = _s2_quadric()
    legs = derived_leg_lengths()
    ok_sq = all(vanishes_on_circle(p**2 - L.subs(g, 0)) for p, L in zip(rho_c, legs, strict=True))
    return ok_sq and ok_ell, {"q_uw": tex(q_uw), "det2": tex(det2)}


@claim
def four_r_squared():
    four = sp.together(sp.expand(4 * printed()["r"] ** 2).subs(c, 1 / sp.sqrt(1 + t**2)))
    return sp.cancel(four - printed()["four_r2"]) == 0, {"four_r_sq": tex(sp.factor(four))}


@claim
def s2_implicit_quartic():
    Q = s2_equation()
    legs = derived_leg_lengths()
    on = composition_vanishes_on_circle(Q, [L.subs(g, 0) for L in legs])  # Q(rho^2 at g = 0) = 0
    return Q.total_degree() == 4 and on, {"degree": str(Q.total_degree()), "terms": str(len(Q.terms()))}


@claim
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
    return ok, {"z": tex(sp.expand(z)), "radius": tex(sp.nsimplify(big + small))}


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


@claim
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
    return ok, {
        "p": tex(P),
        "q": tex(Q),
        "r": tex(R),
        "s": tex(S),
        "omega": tex(omega),
        "gap_ratio": tex(gap_ratio),
    }


@claim
def example_cusp_angles():
    st_ex = _stationary().as_expr().subs(EXAMPLE)
    vals = [sp.simplify(st_ex.subs(t, sp.tan(a))) for a in (-5 * sp.pi / 12, -sp.pi / 12, sp.pi / 4)]
    return all(v == 0 for v in vals) and sp.degree(st_ex, t) == 3, {"st_ex": tex(st_ex)}


@claim
def example_sigma1_parameterisation():
    rG_ex = derived_critical_r().subs(EXAMPLE)
    return vanishes_on_circle(rG_ex - printed()["sigma1_example"]), {"r_gamma": tex(rG_ex)}


@claim
def coordinates_straighten_surfaces():
    ok_full, _ = _jacobian_factorisations()
    rG = derived_critical_r()
    e2, e3 = derived_deltas()
    free = not rG.has(g) and not (e2.has(g) or e3.has(g))
    return ok_full and free
