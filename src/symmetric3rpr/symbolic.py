r"""The paper, checked by sympy: every formula derived again and compared with the one printed.

Each formula of Sections II-V is *derived* here from the definition of the
glide reflection (Section II) and from equations (4)-(6), then compared with
the formula as printed in the paper. :func:`paper_claims` returns one
:class:`Claim` per decidable statement of the paper; a claim that does not
hold is an erratum and its ``detail`` gives the corrected form.

Conventions
-----------
Trigonometric identities are decided exactly: with :math:`c = \cos\psi`,
:math:`s = \sin\psi`, an expression vanishes identically in :math:`\psi` if and
only if the numerator of its normal form modulo :math:`c^2 + s^2 - 1` (the
remainder of the division by this polynomial, monic in :math:`c`) is zero.
Expressions even in :math:`(c, s)` are rewritten in :math:`t = \tan\psi` with
:math:`c^2 = 1/(1+t^2)`, :math:`s = tc`. The parameters :math:`b > 0`,
:math:`d`, :math:`h \ne 0` stay symbolic unless a claim is about the paper's
example :math:`b = h = 1`, :math:`d = 0` (Section III-C).

Derivations are cached (:func:`functools.lru_cache`): a fresh
:func:`paper_claims` takes about 15 s on one core; later calls are free.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass

import sympy as sp

__all__ = [
    "Claim",
    "paper_claims",
    "claims_by_name",
    "derived_leg_lengths",
    "derived_deltas",
    "derived_cubic",
    "derived_critical_r",
    "derived_jacobian",
    "derived_deltoid",
    "deltoid_equation",
    "stationary_cubic",
    "bifurcation_cubic",
    "characteristic_curves",
    "s2_equation",
]

# Symbols. b > 0, h != 0 (Manipulator's rules); c, s = cos psi, sin psi; t = tan psi.
b, d, h = sp.symbols("b d h", real=True)
c, s, t, r, g = sp.symbols("c s t r g", real=True)
delta2, delta3 = sp.symbols("delta2 delta3", real=True)
X, Y, Z = sp.symbols("X Y Z", real=True)  # rho_1^2, rho_2^2, rho_3^2; X is also the unknown of the bifurcation cubic
u0 = sp.symbols("t0", real=True)
_CIRCLE = c**2 + s**2 - 1
_EXAMPLE = {b: 1, d: 0, h: 1}


@dataclass(frozen=True)
class Claim:
    """One decidable claim of the paper and what the computation found.

    Attributes
    ----------
    name : str
        Stable snake_case identifier.
    section : str
        The paper's section, e.g. ``"III-A"``.
    statement : str
        The claim as printed (transcribed).
    holds : bool
        Whether the computation confirms it.
    detail : str
        What the computation found; for a claim that does not hold, the corrected form.
    equation : str or None
        The paper's equation number (e.g. ``"9"``), if the claim is about one.
    """

    name: str
    section: str
    statement: str
    holds: bool
    detail: str
    equation: str | None = None


# ----------------------------------------------------------------- helpers
def _circle_normal_form(expr):
    """Numerator of ``expr`` reduced modulo c^2 + s^2 - 1 (zero iff expr vanishes for all psi)."""
    num = sp.numer(sp.together(sp.expand(expr)))
    return sp.expand(sp.rem(sp.expand(num), _CIRCLE, c))


def _reduce(expr):
    """Normal form modulo c^2 + s^2 - 1 of a polynomial in (c, s) (coefficients may be fractions in b, d, h)."""
    return sp.expand(sp.rem(sp.expand(expr), _CIRCLE, c))


def _vanishes_on_circle(expr):
    return _circle_normal_form(expr) == 0


def _homogenise(expr, degree):
    """Multiply the terms of lower degree in (c, s) by powers of c^2 + s^2, to the given parity-matched degree."""
    poly = sp.Poly(sp.expand(expr), c, s)
    out = 0
    for (i, j), coeff in poly.terms():
        k, rest = divmod(degree - i - j, 2)
        if rest or k < 0:
            raise ValueError(f"degree must match the parity of every term, got a term c^{i} s^{j}")
        out += coeff * c**i * s**j * (c**2 + s**2) ** k
    return sp.expand(out)


def _even_to_t(expr):
    """Rewrite an expression even in (c, s) as a rational function of t = tan psi."""
    e = sp.expand(sp.expand(expr).subs(s, t * c))
    out = 0
    for (k,), coeff in sp.Poly(e, c).terms():
        if k % 2:
            raise ValueError("expression must be even in (cos psi, sin psi)")
        out += coeff / (1 + t**2) ** (k // 2)
    return sp.factor(sp.together(out))


def _ratio(p, q, *gens):
    """p / q if it is a nonzero constant with respect to ``gens``, else None."""
    if sp.expand(q) == 0:
        return None
    ratio = sp.cancel(sp.together(p / q))
    if ratio == 0 or any(ratio.has(v) for v in gens):
        return None
    return sp.factor(ratio)


def _fmt(expr):
    return sp.sstr(expr)


# ----------------------------------------------------------------- derived objects
@functools.lru_cache(maxsize=None)
def _glide_reflection():
    """The glide reflection S (psi, r, g) as a function of a point, and the rigid motion R = S o sigma."""
    n = sp.Matrix([c, s])
    shift = 2 * g * sp.Matrix([-s, c])

    def S(p):
        p = sp.Matrix(p)
        return p - 2 * ((n.T * p)[0] - r) * n + shift

    return S


@functools.lru_cache(maxsize=None)
def derived_leg_lengths():
    r"""Squared leg lengths :math:`\rho_i^2 = |S(A_i) - A_i|^2`, derived from the glide reflection.

    These are equations (4)-(6): :math:`B_i = S(A_i)` for the glide reflection
    :math:`S = (\psi, r, g)` of Section II.

    Returns
    -------
    tuple of sympy.Expr
        :math:`(\rho_1^2, \rho_2^2, \rho_3^2)` in :math:`c = \cos\psi`, :math:`s = \sin\psi`, :math:`r`, :math:`g`.
    """
    S = _glide_reflection()
    out = []
    for A in ((0, 0), (b, 0), (d, h)):
        v = S(A) - sp.Matrix(A)
        out.append(_reduce((v.T * v)[0]))
    return tuple(out)


@functools.lru_cache(maxsize=None)
def derived_deltas():
    r""":math:`\delta_i = (\rho_i^2 - \rho_1^2)/4` from :func:`derived_leg_lengths`, equations (7)-(8).

    Returns
    -------
    tuple of sympy.Expr
        :math:`(\delta_2, \delta_3)` in :math:`c, s, r` (reduced modulo :math:`c^2 + s^2 = 1`).
    """
    r1, r2, r3 = derived_leg_lengths()
    return tuple(sp.expand(sp.rem(sp.expand((ri - r1) / 4), _CIRCLE, c)) for ri in (r2, r3))


@functools.lru_cache(maxsize=None)
def derived_cubic():
    r"""The cubic (9) in :math:`t = \tan\psi`, derived by eliminating :math:`r` between (7) and (8).

    The resultant in :math:`r` of :math:`\delta_2 - \delta_2(\psi, r)` and
    :math:`\delta_3 - \delta_3(\psi, r)` is made homogeneous of degree 3 in
    :math:`(\cos\psi, \sin\psi)` and divided by :math:`\cos^3\psi`; it is
    scaled so that its leading coefficient is :math:`\delta_2 h`, as printed.

    Returns
    -------
    sympy.Poly
        In ``t``, coefficients in ``delta2, delta3, b, d, h``.
    """
    e2, e3 = derived_deltas()
    res = sp.resultant(e2 - delta2, e3 - delta3, r)
    cubic = sp.Poly(sp.expand(_homogenise(res, 3).subs(s, t * c) / c**3), t)
    return sp.Poly(sp.expand(cubic.as_expr() * delta2 * h / cubic.LC()), t)


@functools.lru_cache(maxsize=None)
def derived_jacobian():
    r"""Jacobian determinants derived from equations (4)-(8).

    Returns
    -------
    phi_det : sympy.Expr
        :math:`\det \partial(\delta_2, \delta_3)/\partial(\psi, r)`, in :math:`c, s, r`.
    full_det : sympy.Expr
        :math:`\det \partial(\rho_1^2, \rho_2^2, \rho_3^2)/\partial(\psi, r, g)`, in :math:`c, s, r, g`.
    """
    psi = sp.Symbol("psi", real=True)
    trig = {c: sp.cos(psi), s: sp.sin(psi)}
    back = {sp.cos(psi): c, sp.sin(psi): s}

    def jac(exprs, variables):
        rows = [[sp.diff(e.subs(trig), v) for v in variables] for e in exprs]
        return sp.expand(sp.Matrix(rows).det().subs(back))

    phi_det = jac(derived_deltas(), (psi, r))
    full_det = jac(derived_leg_lengths(), (psi, r, g))
    return (sp.expand(sp.rem(phi_det, _CIRCLE, c)), sp.expand(sp.rem(full_det, _CIRCLE, c)))


@functools.lru_cache(maxsize=None)
def derived_critical_r():
    r"""The jacobian curve :math:`\Gamma` of :math:`\Phi`, equation (11): the root in :math:`r` of :func:`derived_jacobian`.

    Returns
    -------
    sympy.Expr
        :math:`r_\Gamma` in :math:`c = \cos\psi`, :math:`s = \sin\psi`.
    """
    phi_det = sp.Poly(derived_jacobian()[0], r)
    if phi_det.degree() != 1:
        raise ArithmeticError("the jacobian of Phi should be linear in r")
    a1, a0 = phi_det.all_coeffs()
    return sp.expand(_circle_normal_form(-a0) / sp.factor(a1))


@functools.lru_cache(maxsize=None)
def derived_deltoid():
    r"""The curve :math:`C = \Phi(\Gamma)` as rational functions of :math:`t = \tan\psi`, equation (12).

    Returns
    -------
    tuple of sympy.Expr
        :math:`(\delta_2(t), \delta_3(t))`.
    """
    e2, e3 = derived_deltas()
    rG = derived_critical_r()
    return tuple(_even_to_t(e.subs(r, rG)) for e in (e2, e3))


@functools.lru_cache(maxsize=None)
def deltoid_equation():
    r"""Implicit equation of :math:`C`: the discriminant of the cubic (9) in :math:`t`.

    Returns
    -------
    sympy.Poly
        In ``delta2, delta3``, total degree 4 (Section III-A). It is negative far
        from :math:`C` and positive inside :math:`C`, where (9) has three real roots.
    """
    return sp.Poly(sp.discriminant(derived_cubic().as_expr(), t), delta2, delta3)


@functools.lru_cache(maxsize=None)
def stationary_cubic():
    r"""The cubic (13) whose roots are the stationary parameters :math:`t` of (12).

    The gcd of the numerators of :math:`d\delta_2/dt` and :math:`d\delta_3/dt`,
    scaled so that its constant term is :math:`d^2 - db - h^2`, as printed.

    Returns
    -------
    sympy.Poly
        In ``t``.
    """
    p2, p3 = derived_deltoid()
    n2 = sp.numer(sp.together(sp.diff(p2, t)))
    n3 = sp.numer(sp.together(sp.diff(p3, t)))
    gcd = sp.Poly(sp.gcd(sp.expand(n2), sp.expand(n3)), t)
    const = gcd.as_expr().subs(t, 0)
    return sp.Poly(sp.expand(gcd.as_expr() * (d**2 - d * b - h**2) / const), t)


@functools.lru_cache(maxsize=None)
def bifurcation_cubic():
    r"""The cubic in :math:`X = \rho_1^2` whose roots are the bifurcation values :math:`4 r_\mathrm{cusp}^2` (Section IV).

    Derived as the resultant in :math:`t` of the stationary cubic (13) and
    :math:`X - 4 r_\Gamma(t)^2`, made primitive over :math:`\mathbb{Z}[b, d, h]`
    with a positive leading coefficient
    :math:`256 h^4 (d^2 + h^2)((d - b)^2 + h^2)`.

    Returns
    -------
    sympy.Poly
        In ``X``.
    """
    four_r2 = _even_to_t(4 * derived_critical_r() ** 2)
    num, den = sp.fraction(four_r2)
    res = sp.Poly(sp.resultant(stationary_cubic().as_expr(), sp.expand(X * den - num), t), X)
    _, prim = res.primitive()
    if sp.Poly(prim.LC(), b, d, h).coeffs()[0] < 0:
        prim = -prim
    return prim


@functools.lru_cache(maxsize=None)
def characteristic_curves():
    r"""The characteristic curves of Section V, derived as :math:`\Phi^{-1}(C) \setminus \Gamma`.

    :math:`D(\Phi(\psi, r))`, with :math:`D` the :func:`deltoid_equation`, is a
    quartic in :math:`r` divisible by :math:`(r - r_\Gamma)^2`; the quotient is
    a quadratic whose two roots are the characteristic curves.

    Returns
    -------
    centre : sympy.Expr
        :math:`m(\psi)`, the mean of the two curves, in :math:`c, s`.
    half_width_sq : sympy.Expr
        :math:`R^2`, the square of their half distance (a constant).
    quotient : sympy.Poly
        The quadratic in ``r``, :math:`-64 b^4 h^2 ((r - m)^2 - R^2)`.
    """
    e2, e3 = derived_deltas()
    F = _circle_normal_form(deltoid_equation().as_expr().subs({delta2: e2, delta3: e3}))
    q = sp.Poly(sp.expand((h * (r - derived_critical_r())) ** 2), r)
    quotient, rest = sp.div(sp.Poly(F, r), q)
    if _circle_normal_form(rest.as_expr()) != 0:
        raise ArithmeticError("D o Phi is not divisible by (r - r_Gamma)^2")
    quotient = sp.Poly(_circle_normal_form(quotient.as_expr()), r)
    a2, a1, a0 = quotient.all_coeffs()
    centre = sp.expand(-a1 / (2 * a2))
    half_width_sq = sp.factor(_reduce(centre**2 - a0 / a2))
    return centre, half_width_sq, quotient


@functools.lru_cache(maxsize=None)
def _s2_resultant():
    """Resultant in t of (9) and the equation for 4 r^2 (Section III-B), as a Poly in delta2."""
    cubic = derived_cubic().as_expr()
    eq = sp.expand(X * b**2 * (1 + t**2) - (delta2**2 * (1 + t**2) ** 2 - 2 * delta2 * b**2 * (1 + t**2) + b**4))
    return sp.Poly(sp.resultant(cubic, eq, t), delta2)


@functools.lru_cache(maxsize=None)
def s2_equation():
    r"""Implicit equation of :math:`S_2` in :math:`(X, Y, Z) = (\rho_1^2, \rho_2^2, \rho_3^2)` (Section III-B).

    Obtained by eliminating :math:`t` between (9) and :math:`4r^2 = \rho_1^2`
    (the resultant carries an extra factor :math:`\delta_2^2`, removed here).

    Returns
    -------
    sympy.Poly
        In ``X, Y, Z``, total degree 4.
    """
    quotient, rest = sp.div(_s2_resultant(), sp.Poly(delta2**2, delta2))
    if not rest.is_zero:
        raise ArithmeticError("the resultant is not divisible by delta2^2")
    expr = quotient.as_expr().subs({delta2: (Y - X) / 4, delta3: (Z - X) / 4})
    return sp.Poly(sp.expand(expr), X, Y, Z)


# ----------------------------------------------------------------- printed formulas
def _printed():
    """The paper's formulas, transcribed (c = cos psi, s = sin psi, t = tan psi)."""
    return {
        "rho": (4 * (r**2 + g**2), 4 * ((b * c - r) ** 2 + g**2), 4 * ((d * c + h * s - r) ** 2 + g**2)),
        "delta": (-2 * b * c * r + b**2 * c**2, (d * c + h * s) ** 2 - 2 * r * (d * c + h * s)),
        "cubic": delta2 * h * t**3 + (b * h**2 - b * delta3 + delta2 * d) * t**2
        + (2 * b * d * h - b**2 * h + delta2 * h) * t - b * delta3 + delta2 * d + b * d**2 - b**2 * d,
        "r": (b * c - delta2 / (b * c)) / 2,
        "critical_r": c / h * ((h**2 + b * d - d**2) * c * s + (2 * d - b) * h * c**2 + (b - d) * h),
        "deltoid": (
            b * ((2 * d - b) * h * t**2 + (2 * d**2 - 2 * b * d - 2 * h**2) * t + (b - 2 * d) * h)
            / ((1 + t**2) ** 2 * h),
            (h * t + d) ** 2 * (h * t**2 + 2 * (d - b) * t - h) / ((1 + t**2) ** 2 * h),
        ),
        "stationary": (b - 2 * d) * h * t**3 + 3 * (h**2 - d**2 + d * b) * t**2 + 3 * h * (2 * d - b) * t
        + d**2 - d * b - h**2,
        "stationary_disc": 108 * (d**2 + h**2) ** 2 * ((d - b) ** 2 + h**2) ** 2,
        "tan3psi": (d**2 - b * d - h**2) / ((b - 2 * d) * h),
        "four_r2": delta2**2 * (1 + t**2) / b**2 - 2 * delta2 + b**2 / (1 + t**2),
        "bif_const": 4 * h**2 * (-2 * d + b) ** 2 * (d**3 - 2 * b * d**2 + h**2 * d + b**2 * d - 2 * b * h**2) ** 2
        * (-(h**2) + 2 * b * d - d**2) ** 2,
        "char_centre": (h * (2 * d + b) * c + (h**2 + b * d - d**2) * s) / (4 * h),
        "char_half_sq": (h**2 + d**2) * (h**2 + d**2 + b**2 - 2 * b * d) / (16 * h**2),
        "sigma1_example": -c * (-1 - s * c + c**2),
    }


# ----------------------------------------------------------------- the claims
def _section_ii():
    P = _printed()
    out = []
    S = _glide_reflection()

    # (1)-(3): R = S o sigma, sigma the reflection in (A1A2).
    lin = sp.Matrix.hstack(S((1, 0)) - S((0, 0)), S((0, 1)) - S((0, 0)))
    R_lin = lin * sp.diag(1, -1)
    cos_phi, sin_phi = -(c**2 - s**2), -2 * c * s  # cos, sin of 2 psi + pi
    rot = sp.Matrix([[cos_phi, -sin_phi], [sin_phi, cos_phi]])
    trans = S((0, 0))
    ok_rot = all(_vanishes_on_circle(e) for e in (R_lin - rot))
    ok_trans = all(sp.expand(e) == 0 for e in trans - sp.Matrix([2 * (r * c - g * s), 2 * (r * s + g * c)]))
    platform = [R_lin * sp.Matrix(p) + trans for p in ((0, 0), (b, 0), (d, -h))]
    ok_platform = all(_vanishes_on_circle(e) for p, A in zip(platform, ((0, 0), (b, 0), (d, h)), strict=True)
                      for e in p - S(A))
    out.append(Claim(
        "rigid_motion_relation", "II",
        "S is the orthogonal symmetry with respect to (A1A2) followed by R; phi = 2 psi + pi (mod 2 pi), "
        "x = 2(r cos psi - g sin psi), y = 2(r sin psi + g cos psi).",
        ok_rot and ok_trans and ok_platform,
        "Derived: the linear part of S o sigma is the rotation of angle 2 psi + pi "
        f"({'verified' if ok_rot else 'FAILS'}), S(A1) = (2(rc - gs), 2(rs + gc)) "
        f"({'verified' if ok_trans else 'FAILS'}); R maps the platform's own coordinates (0,0), (b,0), (d,-h) "
        f"onto S(A_i) ({'verified' if ok_platform else 'FAILS'}), so B_i = S(A_i).",
        "1"))

    # identification (psi + pi, -r, -g) ~ (psi, r, g)
    flip = {c: -c, s: -s, r: -r, g: -g}
    same = all(sp.expand(e1 - e2.xreplace(flip)) == 0
               for A in ((0, 0), (1, 0), (0, 1)) for e1, e2 in zip(S(A), S(A), strict=True))
    out.append(Claim(
        "psi_identification", "II",
        "Identification of (-pi/2, r, g) with (pi/2, -r, -g).",
        same,
        "(psi + pi, -r, -g) is the same glide reflection as (psi, r, g): the images of three "
        "non-collinear points agree identically in psi, so the identification is exact "
        f"({'verified' if same else 'FAILS'}).",
        None))

    # (4)-(6)
    legs = derived_leg_lengths()
    ok = [_vanishes_on_circle(a - p) for a, p in zip(legs, P["rho"], strict=True)]
    out.append(Claim(
        "leg_lengths", "II",
        "rho1^2 = 4(r^2 + g^2), rho2^2 = 4((b cos psi - r)^2 + g^2), rho3^2 = 4((d cos psi + h sin psi - r)^2 + g^2).",
        all(ok),
        "Derived as |S(A_i) - A_i|^2 for the glide reflection S = (psi, r, g): equal to the printed "
        f"(4), (5), (6): {ok}.",
        "4"))

    # (7)-(8)
    e2, e3 = derived_deltas()
    ok = [_vanishes_on_circle(a - p) for a, p in zip((e2, e3), P["delta"], strict=True)]
    indep = not (e2.has(g) or e3.has(g))
    out.append(Claim(
        "delta_formulas", "II",
        "delta2 = -2 b cos(psi) r + b^2 cos(psi)^2, delta3 = (d cos psi + h sin psi)^2 - 2 r (d cos psi + h sin psi); "
        "these depend only on psi and r, not on g.",
        all(ok) and indep,
        f"(rho_i^2 - rho_1^2)/4 from (4)-(6): delta2 = {_fmt(e2)}, delta3 = {_fmt(e3)}; equal to (7), (8): {ok}; "
        f"free of g: {indep}.",
        "7"))

    # (9)
    cubic = derived_cubic()
    ratio = _ratio(cubic.as_expr(), P["cubic"], t, delta2, delta3)
    out.append(Claim(
        "cubic_in_tan_psi", "II",
        "Eliminating r between (7) and (8) and writing the result in t = tan(psi) gives the cubic (9).",
        ratio == 1,
        f"Resultant in r of (7), (8), homogenised in (cos, sin) and divided by cos^3: {_fmt(cubic.as_expr())}; "
        f"it equals the printed (9) (ratio {ratio}; the raw resultant is -2 times (9)).",
        "9"))

    # generic count 3 or 1
    D = deltoid_equation()
    lead = sp.factor(sum(coef * delta2**i * delta3**j for (i, j), coef in D.terms() if i + j == 4))
    q = h**2 * delta2**2 + (d * delta2 - b * delta3) ** 2
    lead_ratio = _ratio(lead, q**2, delta2, delta3)
    centre = sp.Rational(1, 4)
    inside = D.as_expr().subs(_EXAMPLE).subs({delta2: centre, delta3: centre})
    ok = (not D.is_zero) and lead_ratio is not None and bool(sp.factor(lead_ratio).subs(_EXAMPLE) < 0) \
        and bool(inside > 0)
    out.append(Claim(
        "dkp_real_root_count", "II",
        "Generically there are 3 or 1 real solutions, depending on the sign of the discriminant of the equation.",
        ok,
        "The discriminant D(delta2, delta3) of (9) is a nonzero polynomial, so generically the roots are simple; "
        "a real cubic has 3 real roots when D > 0 and 1 when D < 0, and each real root t gives one psi in "
        "(-pi/2, pi/2) and one r by (10). Both signs occur: the quartic part of D is "
        f"{_fmt(lead_ratio)} * (h^2 delta2^2 + (d delta2 - b delta3)^2)^2 < 0 (D < 0 far from C), and in the "
        f"example D(1/4, 1/4) = {inside} > 0.",
        "9"))

    # (10)
    (r_sol,) = sp.solve(e2 - delta2, r)
    ok = _vanishes_on_circle(r_sol - P["r"])
    out.append(Claim(
        "r_from_psi", "II",
        "Compute r from psi using (7): r = (b cos(psi) - delta2/(b cos(psi)))/2.",
        ok, f"Solving (7) for r gives {_fmt(sp.factor(r_sol))}, equal to (10): {ok}.", "10"))

    # g from (4)
    rho1 = sp.Symbol("rho1_sq", positive=True)
    g_sols = sp.solve(legs[0] - rho1, g)
    ok = len(g_sols) == 2 and sp.simplify(g_sols[0] + g_sols[1]) == 0 and \
        sp.simplify(g_sols[0] ** 2 - (rho1 - 4 * r**2) / 4) == 0
    out.append(Claim(
        "g_two_opposite_solutions", "II",
        "Solve (4) for g. It has two real opposite solutions when rho1^2 > 4 r^2.",
        ok,
        f"g = +-sqrt(rho1^2/4 - r^2) (solutions {g_sols}): two opposite reals iff rho1^2 > 4 r^2, "
        "a double root g = 0 when rho1^2 = 4 r^2.", "4"))

    # psi = +-pi/2 <=> delta2 = 0
    lc = cubic.LC()
    at_half_pi = e2.subs({c: 0, s: 1})
    ok = sp.factor(lc) == delta2 * h and at_half_pi == 0
    out.append(Claim(
        "t_infinity_iff_delta2_zero", "II",
        "psi = +-pi/2 (t = infinity) corresponds to the vanishing of the third degree term of (9), "
        "which occurs when delta2 = 0.",
        ok,
        f"Leading coefficient of (9): {lc} (zero iff delta2 = 0 since h != 0); at psi = pi/2, (7) gives "
        f"delta2 = {at_half_pi} for every r.", "9"))

    # r at psi = pi/2
    (r_half,) = sp.solve(e3.subs({c: 0, s: 1}) - delta3, r)
    ok = sp.simplify(r_half - (h**2 - delta3) / (2 * h)) == 0
    out.append(Claim(
        "r_at_half_pi", "II",
        "For psi = pi/2 one can use (8) to compute r, which gives r = (h^2 - delta3)/2h.",
        ok, f"(8) at psi = pi/2 gives r = {_fmt(r_half)}.", "8"))
    return out


def _section_iii():
    P = _printed()
    out = []
    phi_det, full_det = derived_jacobian()
    rG = derived_critical_r()
    e2, e3 = derived_deltas()

    # Singular set
    ok_full = _vanishes_on_circle(full_det - 512 * b * h * g * (rG - r))
    ok_phi = _vanishes_on_circle(phi_det - 4 * b * h * (rG - r))
    out.append(Claim(
        "singular_set_factorisation", "III",
        "The singular surface in the joint space is the union of S1 and S2, corresponding to steps 1 and 3 "
        "of the resolution of the DKP; Sigma1 is the set of (psi, r, g) with (psi, r) on Gamma.",
        ok_full and ok_phi,
        "det d(rho1^2, rho2^2, rho3^2)/d(psi, r, g) = 512 b h g (r_Gamma(psi) - r) "
        f"({ok_full}) and det dPhi/d(psi, r) = 4 b h (r_Gamma(psi) - r) ({ok_phi}): the critical set is "
        "{g = 0} (step 3) union Gamma x R_g (step 1).", None))

    # S1 = cylinder cap joint space?  Exact witness in the paper's example.
    ex = dict(_EXAMPLE)
    p2, p3 = (e.subs(ex) for e in derived_deltoid())
    t0 = sp.Integer(-2)
    pt = (p2.subs(t, t0), p3.subs(t, t0))
    four_rG2 = _even_to_t(4 * rG**2).subs(ex).subs(t, t0)
    cub = sp.Poly(derived_cubic().as_expr().subs(ex).subs({delta2: pt[0], delta3: pt[1]}), t)
    quo, rest = sp.div(cub, sp.Poly((t - t0) ** 2, t))
    t1 = sp.solve(quo.as_expr(), t)[0]
    four_r12 = sp.nsimplify(sp.expand(4 * ((1 / sp.sqrt(1 + t1**2) - pt[0] * sp.sqrt(1 + t1**2)) / 2) ** 2))
    level = (four_rG2 + four_r12) / 2
    rho_sq = (level, level + 4 * pt[0], level + 4 * pt[1])
    witness = rest.is_zero and four_r12 < level < four_rG2 and all(v > 0 for v in rho_sq)
    out.append(Claim(
        "s1_is_cylinder_in_joint_space", "III-A",
        "The surface S1 is the intersection of the actuated joint space with a cylinder having generatrix "
        "parallel to (1,1,1) and basis a curve C in the plane (delta2, delta3).",
        not witness,
        "Does not hold as stated: S1 (the image of Sigma1) is only the part of that cylinder where "
        "rho1^2 >= 4 r_Gamma(psi)^2 at the tangency parameter psi of the point of C, i.e. the union of the "
        "half-lines {Phi(psi, r_Gamma) , rho1^2 >= 4 r_Gamma^2}; the rest of the cylinder can be in the joint space. "
        f"Exact witness (b = h = 1, d = 0): t0 = tan psi = {t0} gives the point {pt} of C with 4 r_Gamma^2 = "
        f"{four_rG2}; at rho1^2 = {level}, i.e. rho^2 = {rho_sq}, the double root t0 of (9) has g^2 < 0, while the "
        f"simple root t1 = {t1} has 4 r^2 = {four_r12} < rho1^2: the DKP has two real, nonsingular solutions "
        "there, so this point of cylinder and joint space is not on S1. Corrected: S1 = {(rho1^2, rho1^2 + 4 "
        "delta2, rho1^2 + 4 delta3) : (delta2, delta3) = Phi(psi, r_Gamma(psi)), rho1^2 >= 4 r_Gamma(psi)^2} "
        "(the paper itself later says 'a part of a cylinder', Section III-C).",
        None))

    # deltoid equation: discriminant is an irreducible quartic vanishing on (12)
    D = deltoid_equation()
    deg = D.total_degree()
    factors = sp.factor_list(D.as_expr(), delta2, delta3)[1]
    on_curve = sp.cancel(D.as_expr().subs({delta2: derived_deltoid()[0], delta3: derived_deltoid()[1]})) == 0
    irreducible = len(factors) == 1 and factors[0][1] == 1
    out.append(Claim(
        "deltoid_equation_is_quartic", "III-A",
        "An equation for C can be obtained as the discriminant of equation (9); it is a quartic.",
        deg == 4 and on_curve and irreducible,
        f"disc_t (9) has total degree {deg} in (delta2, delta3), is irreducible over Q(b, d, h) ({irreducible}) "
        f"and vanishes identically on (12) ({on_curve}).", "9"))

    # (11)
    ok = _vanishes_on_circle(rG - P["critical_r"])
    out.append(Claim(
        "jacobian_curve", "III-A",
        "The jacobian curve Gamma of Phi: r = cos(psi)/h ((h^2 + bd - d^2) cos psi sin psi + (2d - b) h cos^2 psi + (b - d) h).",
        ok, f"Root in r of det dPhi = 4 b h (r_Gamma - r): r_Gamma = {_fmt(rG)}; equal to (11): {ok}.", "11"))

    odd = sp.expand(rG.xreplace({c: -c, s: -s}) + rG) == 0
    out.append(Claim(
        "critical_r_odd", "III-A", "Observe that r(psi + pi) = -r(psi).", odd,
        "r_Gamma has only terms of degree 1 and 3 in (cos psi, sin psi), which change sign under psi -> psi + pi.",
        "11"))

    # (12)
    dd = derived_deltoid()
    ok = [sp.cancel(a - p) == 0 for a, p in zip(dd, P["deltoid"], strict=True)]
    out.append(Claim(
        "deltoid_parameterisation", "III-A",
        "C is the image of Gamma by Phi and can be parameterized by rational functions of t = tan(psi) as (12).",
        all(ok), f"Phi(psi, r_Gamma(psi)) in t: delta2 = {_fmt(dd[0])}, delta3 = {_fmt(dd[1])}; equal to (12): {ok}.",
        "12"))

    # rational quartic: proper parameterisation of degree 4
    nums = [sp.numer(sp.together(e)) for e in dd]
    den = sp.denom(sp.together(dd[0]))
    A = sp.expand(nums[0] * den.subs(t, u0) - nums[0].subs(t, u0) * den)
    B = sp.expand(nums[1] * den.subs(t, u0) - nums[1].subs(t, u0) * den)
    G = sp.factor(sp.gcd(A, B))
    proper = _ratio(G, t - u0, t, u0) is not None
    tdeg = max(sp.Poly(e, t).degree() for e in nums + [den])
    out.append(Claim(
        "rational_quartic", "III-A", "So C is indeed a rational quartic.",
        proper and deg == 4 and on_curve and tdeg == 4,
        f"(12) has degree {tdeg} in t and is proper: gcd_t of P(t) - P(t0) is {G}, so a generic point of C has "
        "one parameter and C has degree 4; it satisfies the irreducible quartic disc_t (9) = 0.", "12"))

    # (13): stationary points
    st = stationary_cubic()
    ratio = _ratio(st.as_expr(), P["stationary"], t)
    n2 = sp.factor(sp.numer(sp.together(sp.diff(dd[0], t))))
    n3 = sp.factor(sp.numer(sp.together(sp.diff(dd[1], t))))
    out.append(Claim(
        "stationary_cubic", "III-A",
        "The stationary points of the parameterization correspond to the roots of the cubic (13).",
        ratio == 1,
        f"Numerators of d delta2/dt and d delta3/dt: {_fmt(n2)} and {_fmt(n3)}; their gcd is (13) (ratio {ratio}); "
        "the extra factor (h t + d) of the second does not vanish the first.", "13"))

    disc13 = sp.factor(sp.discriminant(st.as_expr(), t))
    ok = sp.expand(disc13 - P["stationary_disc"]) == 0
    out.append(Claim(
        "stationary_cubic_discriminant", "III-A",
        "The discriminant 108 (d^2 + h^2)^2 ((d - b)^2 + h^2)^2 of this cubic equation is strictly positive.",
        ok, f"disc_t (13) = {disc13}: > 0 since h != 0.", "13"))

    # three real, ordinary cusps
    x1, y1 = (sp.diff(e, t) for e in dd)
    x2, y2 = (sp.diff(e, t) for e in (x1, y1))
    x3, y3 = (sp.diff(e, t) for e in (x2, y2))
    w23 = sp.numer(sp.together(x2 * y3 - x3 * y2))
    res_ord = sp.factor(sp.resultant(st.as_expr(), sp.expand(w23), t))
    # b = 2d: (13) loses its leading term; the third cusp is at t = infinity; check it in u = -1/t.
    u = sp.Symbol("u")
    at_inf = {d: b / 2}
    xu, yu = (sp.together(e.subs(at_inf).subs(t, -1 / u)) for e in dd)
    xu1, yu1 = sp.diff(xu, u).subs(u, 0), sp.diff(yu, u).subs(u, 0)
    xu2, yu2 = sp.diff(xu, u, 2).subs(u, 0), sp.diff(yu, u, 2).subs(u, 0)
    xu3, yu3 = sp.diff(xu, u, 3).subs(u, 0), sp.diff(yu, u, 3).subs(u, 0)
    w_inf = sp.factor(xu2 * yu3 - xu3 * yu2)
    quad = sp.Poly(st.as_expr().subs(at_inf), t)
    res_quad = sp.factor(sp.resultant(quad.as_expr(), sp.expand(w23.subs(at_inf)), t))
    ok = (sp.simplify(xu1) == 0 and sp.simplify(yu1) == 0 and w_inf != 0 and res_quad != 0
          and sp.expand(disc13 - P["stationary_disc"]) == 0)
    out.append(Claim(
        "three_real_cusps", "III-A",
        "There are always three real roots and hence three real cusps on the curve C.",
        ok,
        "The discriminant of (13) is > 0: three distinct real roots. They are ordinary cusps: the resultant of "
        f"(13) and det(P'', P''') is {res_ord}, nonzero unless b = 2d. For b = 2d, (13) has degree 2 (two "
        "finite roots, resultant with det(P'', P''') "
        f"{res_quad}) and the third cusp is at t = infinity (psi = pi/2): in u = -1/t, P'(0) = 0 and "
        f"det(P'', P''') = {w_inf}. So 'three real roots' holds projectively (for b = 2d one is t = infinity).",
        "13"))

    # (14)
    k = sp.Symbol("K")
    tan3 = (3 * t - t**3) / (1 - 3 * t**2)
    lhs = sp.numer(sp.together(tan3 - P["tan3psi"]))
    ratio = _ratio(sp.expand(lhs), st.as_expr(), t)
    out.append(Claim(
        "cusp_angle_equation", "III-A",
        "Transforming the equation to an equation in psi, one obtains tan(3 psi) = (d^2 - bd - h^2)/((b - 2d) h).",
        ratio is not None,
        "With tan 3psi = (3t - t^3)/(1 - 3t^2), the numerator of tan 3psi - (d^2 - bd - h^2)/((b - 2d)h) is "
        f"{ratio} times (13); for b = 2d both read 'tan 3psi = infinity', i.e. 3 psi = pi/2 (mod pi).", "14"))
    del k

    # only three singular points
    lines = []
    ok_sing = True
    for geo in (_EXAMPLE, {b: sp.Rational(3, 2), d: sp.Rational(2, 5), h: sp.Rational(7, 4)}):
        Dg = D.as_expr().subs(geo)
        Gb = sp.groebner([Dg, sp.diff(Dg, delta2), sp.diff(Dg, delta3)], delta2, delta3, order="lex")
        polys = list(Gb.exprs)
        last = sp.Poly(polys[-1], delta3)
        n_pts = sp.degree(sp.sqf_part(last.as_expr()), delta3)
        linear = len(polys) == 2 and sp.degree(polys[0], delta2) == 1
        st_g = sp.Poly(st.as_expr().subs(geo), t)
        cusps_sing = all(
            abs(sp.N(last.as_expr().subs(delta3, dd[1].subs(geo).subs(t, tr)))) < 1e-8
            for tr in sp.real_roots(st_g))
        ok_sing = ok_sing and linear and n_pts == 3 and cusps_sing
        lines.append(f"{geo}: {n_pts} singular points (complex, affine), the cusps among them: {cusps_sing}")
    # points at infinity are smooth: F3 does not vanish where the (double) quartic part vanishes
    f3 = sum(coef * delta2**i * delta3**j for (i, j), coef in D.terms() if i + j == 3)
    q = h**2 * delta2**2 + (d * delta2 - b * delta3) ** 2
    res_inf = sp.factor(sp.resultant(q.subs(delta3, 1), sp.expand(f3.subs(delta3, 1)), delta2))
    ok_sing = ok_sing and res_inf != 0
    out.append(Claim(
        "only_three_singular_points", "III-A",
        "The curve C has no other singular point than the three cusps (a rational quartic may have only up to "
        "three singular points).",
        ok_sing,
        "An irreducible plane quartic has at most 3 singular points (genus 0 = 3 - sum of delta-invariants), and "
        "C has 3 cusps, so there is no other, real or complex. Checked directly: " + "; ".join(lines)
        + f"; the two points at infinity are smooth (resultant {res_inf} != 0).", None))

    # deltoid shape: no inflection point
    w12 = sp.factor(sp.together(x1 * y2 - x2 * y1))
    ratio = _ratio(w12, 4 * b * st.as_expr() ** 2 / (h * (1 + t**2) ** 6), t)
    out.append(Claim(
        "deltoid_shape", "III-A",
        "The curve C always has the shape of a deltoid, i.e. a closed curve with three cusps connected by arcs "
        "concave to the exterior.",
        ratio == 1,
        f"det(P', P'') = {_fmt(w12)} = 4 b (13)^2 / (h (1 + t^2)^6): it vanishes only at the cusps, so the "
        "three arcs have no inflection point and all turn the same way (sign of b/h); C is closed (period pi "
        "in psi) with three cusps and no other singular point (claim only_three_singular_points).", None))

    # III-B: Sigma2
    out.append(Claim(
        "sigma2_is_g_zero", "III-B",
        "The second critical surface Sigma2 in the workspace is simply given by g = 0; so it is independent of "
        "the geometry of the manipulator.",
        ok_full,
        "The factor g of det d(rho^2)/d(psi, r, g) = 512 b h g (r_Gamma - r) does not involve b, d, h.", None))

    # (15)-(17)
    rho_c = (2 * r, 2 * (r - b * c), 2 * (r - d * c - h * s))
    legs = derived_leg_lengths()
    ok_sq = all(_vanishes_on_circle(p**2 - L.subs(g, 0)) for p, L in zip(rho_c, legs, strict=True))
    R1, R2, R3 = sp.symbols("rho1 rho2 rho3")
    cc = (R1 - R2) / (2 * b)
    ss = ((R1 - R3) - d * (R1 - R2) / b) / (2 * h)
    quadric = sp.expand(cc**2 + ss**2 - 1)
    on = _vanishes_on_circle(quadric.subs({R1: rho_c[0], R2: rho_c[1], R3: rho_c[2]}))
    U, W = sp.symbols("U W")  # U = rho1 - rho2, W = rho1 - rho3
    q_uw = sp.expand(cc**2 + ss**2).subs({R1: U + R2}).subs({R2: R1 - U})
    q_uw = sp.expand(q_uw.subs(R3, R1 - W))
    free = not q_uw.has(R1)  # depends only on rho1 - rho2, rho1 - rho3: generatrix (1, 1, 1)
    A_ = q_uw.coeff(U, 2)
    det2 = sp.factor(A_ * q_uw.coeff(W, 2) - (q_uw.coeff(U, 1).coeff(W, 1) / 2) ** 2)
    ok_ell = free and sp.factor(A_).could_extract_minus_sign() is False and sp.simplify(det2 - 1 / (16 * b**2 * h**2)) == 0
    out.append(Claim(
        "s2_elliptic_cylinder", "III-B",
        "S2 is the image of the elliptic cylinder rho1 = 2r, rho2 = 2(r - b cos psi), rho3 = 2(r - d cos psi - h sin psi) "
        "by (rho1, rho2, rho3) -> (rho1^2, rho2^2, rho3^2).",
        ok_sq and on and ok_ell,
        f"Squares of (15)-(17) = (4)-(6) at g = 0 ({ok_sq}). Eliminating psi: cos psi = U/(2b), "
        "sin psi = (W - dU/b)/(2h) with U = rho1 - rho2, W = rho1 - rho3, so the surface is "
        f"{_fmt(q_uw)} = 1 ({on}), a positive definite quadratic form in (U, W) (determinant {det2} > 0): "
        "an elliptic cylinder with generatrix (1, 1, 1).", "15"))

    # 4 r^2
    r10 = P["r"]
    four = sp.together(sp.expand(4 * r10**2).subs(c, 1 / sp.sqrt(1 + t**2)))
    ok = sp.cancel(four - P["four_r2"]) == 0
    out.append(Claim(
        "four_r_squared", "III-B",
        "rho1^2 = delta2^2 (1 + t^2)/b^2 - 2 delta2 + b^2/(1 + t^2), the expression for 4 r^2 derived from (10).",
        ok, f"4 r^2 from (10) with cos^2 psi = 1/(1 + t^2): {_fmt(sp.factor(four))}; equal to the printed: {ok}.",
        "10"))

    # S2 implicit quartic
    Q = s2_equation()
    sub = {X: legs[0].subs(g, 0), Y: legs[1].subs(g, 0), Z: legs[2].subs(g, 0)}
    on = _vanishes_on_circle(Q.as_expr().subs(sub))
    out.append(Claim(
        "s2_implicit_quartic", "III-B",
        "The implicit equation of S2 obtained by eliminating t between (9) and the expression of 4 r^2 is a "
        "quartic equation in rho1^2, rho2^2, rho3^2.",
        Q.total_degree() == 4 and on,
        f"The resultant is delta2^2 times a polynomial of total degree {Q.total_degree()} in (rho1^2, rho2^2, "
        f"rho3^2) ({len(Q.terms())} terms) that vanishes on S2 ({on}); the factor delta2^2 comes from the root "
        "t = infinity of (9) when delta2 = 0.", None))

    # III-C: the example
    w = sp.Symbol("w")
    ce, se = (w + 1 / w) / 2, (w - 1 / w) / (2 * sp.I)
    z0 = sp.Rational(1, 4) + sp.I / 4
    rG_ex = rG.subs(ex)
    zc = (e2 + sp.I * e3).subs(ex).subs(r, rG_ex)
    z = sp.expand(sp.expand(zc.subs({c: ce, s: se}) - z0) * w**2) / w**2
    terms = sp.Poly(sp.expand(z * w**2), w).terms()
    exps = sorted((k[0] - 2, v) for k, v in terms)
    two_terms = [e for e, _ in exps] == [-2, 4]
    big, small = (sp.Abs(v) for _, v in exps)
    ok_h = two_terms and sp.simplify(big - 2 * small) == 0 and sp.simplify((big + small) ** 2 - sp.Rational(9, 8)) == 0
    out.append(Claim(
        "example_hypocycloid", "III-C",
        "For b = 1, h = 1, d = 0 the curve C is a hypocycloid with three cusps (a deltoid) inscribed in the circle "
        "with center (1/4, 1/4) and radius sqrt(9/8).",
        ok_h,
        f"With w = exp(i psi), delta2 + i delta3 - (1/4 + i/4) = {_fmt(sp.expand(z))}: in u = w^-2 this is "
        "A u + B u^-2 with |A| = 2|B| = sqrt(2)/2, a hypocycloid with three cusps (rolling radius sqrt(2)/4), "
        f"inscribed in the circle of radius |A| + |B| = {sp.nsimplify(big + small)} = sqrt(9/8) centred at (1/4, 1/4), "
        "which it touches at the cusps.", "12"))

    st_ex = st.as_expr().subs(ex)
    angles = (-5 * sp.pi / 12, -sp.pi / 12, sp.pi / 4)
    vals = [sp.simplify(st_ex.subs(t, sp.tan(a))) for a in angles]
    ok = all(v == 0 for v in vals) and sp.degree(st_ex, t) == 3
    out.append(Claim(
        "example_cusp_angles", "III-C",
        "The three cusps on C correspond to the values -5 pi/12, -pi/12, pi/4 of psi.",
        ok, f"(13) for the example is {_fmt(st_ex)}; at t = tan(-5pi/12), tan(-pi/12), tan(pi/4) it takes {vals}: "
        "these are its three roots.", "14"))

    ok = _vanishes_on_circle(rG_ex - P["sigma1_example"])
    out.append(Claim(
        "example_sigma1_parameterisation", "III-C",
        "The critical surface Sigma1 is parameterized by (psi, -cos(psi)(-1 - sin(psi) cos(psi) + cos(psi)^2), g).",
        ok, f"r_Gamma for b = h = 1, d = 0: {_fmt(rG_ex)}; equal to the printed: {ok}.", "11"))
    return out


def _section_iv():
    P = _printed()
    out = []
    legs = derived_leg_lengths()
    rG = derived_critical_r()
    st = stationary_cubic()

    # half-lines
    lam = sp.Symbol("lambda")
    shifted = [L.subs(g, g + 0) for L in legs]
    diffs = [sp.expand(L - L.subs(g, 0)) for L in shifted]
    ok = all(sp.expand(dl - 4 * g**2) == 0 for dl in diffs)
    out.append(Claim(
        "cusp_half_lines", "IV",
        "The singular surface S1 has three half-lines of cusps, all parallel to (1,1,1); the origin of each "
        "corresponds to g = 0, with rho1^2 = 4 r_cusp^2.",
        ok,
        "Along the line (psi_cusp, r_cusp, g) of Sigma1, rho_i^2(g) - rho_i^2(0) = 4 g^2 for i = 1, 2, 3: the image "
        "is the half-line from the point at g = 0 (rho1^2 = 4 r_cusp^2) in the direction (1,1,1), covered twice "
        "(g and -g).", None))
    del lam

    # psi_cusp formula
    K = P["tan3psi"]
    roots_ok = []
    for geo in ({b: 1, d: 0, h: 1}, {b: 3, d: 1, h: 2}, {b: 2, d: -1, h: sp.Rational(1, 2)}):
        base = sp.atan(K.subs(geo)) / 3
        vals = [sp.N(st.as_expr().subs(geo).subs(t, sp.tan(base + k * sp.pi / 3)), 30) for k in range(3)]
        roots_ok.append(all(abs(v) < 1e-20 for v in vals))
    ok = all(roots_ok)
    out.append(Claim(
        "cusp_angle_formula", "IV",
        "psi_cusp = (1/3) arctan((d^2 - bd - h^2)/((b - 2d) h)) + k pi/3 (mod pi), k = 0, 1, 2.",
        ok,
        "Every solution of tan 3psi = K is arctan(K)/3 + k pi/3 (mod pi), three distinct values mod pi, which are "
        "then the three roots of (13) (equation (14)); checked to 20 digits on three geometries "
        f"({roots_ok}). For b = 2d the formula reads arctan(infinity) = pi/2.", "14"))

    # triple solutions over cusps
    dd = derived_deltoid()
    cub = derived_cubic().as_expr()
    C9 = sp.Poly(sp.numer(sp.together(cub.subs({delta2: dd[0].subs(t, u0), delta3: dd[1].subs(t, u0)}))), t)
    quo, rest = sp.div(C9, sp.Poly((t - u0) ** 2, t))
    third = quo.as_expr().subs(t, u0)
    ratio = _ratio(sp.expand(third), st.as_expr().subs(t, u0), u0)
    ok = rest.is_zero and ratio is not None
    out.append(Claim(
        "triple_solutions_over_cusps", "IV",
        "Over each of these cusps there are two triple solutions of the DKP, corresponding to opposite values of g.",
        ok,
        "At the point of C of parameter t0, (9) is divisible by (t - t0)^2; the remaining linear factor vanishes at "
        f"t0 iff {ratio} * (13)(t0) = 0: over a cusp t0 is a triple root, and g = +-sqrt(rho1^2/4 - r_cusp^2) "
        "gives two opposite triple solutions (g != 0 off the origin of the half-line).", None))

    # bifurcation cubic constant term
    bif = bifurcation_cubic()
    coeffs = bif.all_coeffs()
    const = coeffs[-1]
    lead = sp.factor(coeffs[0])
    ratio = sp.cancel(const / P["bif_const"])
    fr = _even_to_t(4 * rG**2)
    out.append(Claim(
        "bifurcation_cubic_constant_term", "IV",
        "These three values for rho1^2 are the roots of a third degree polynomial whose constant term is "
        "4h^2 (-2d + b)^2 (d^3 - 2bd^2 + h^2 d + b^2 d - 2bh^2)^2 (-h^2 + 2bd - d^2)^2.",
        ratio in (1, -1),
        f"4 r_Gamma^2 = {_fmt(fr)}; the resultant with (13) gives, made primitive over Z[b, d, h], a cubic with "
        f"leading coefficient {lead} and constant term {sp.factor(const)}, i.e. {ratio} times the printed one. "
        "A polynomial's constant term is only defined up to the normalisation; the printed one is exactly the "
        "constant term of the primitive cubic normalised with the negative leading coefficient "
        f"{sp.factor(-lead)}. Normalisation-free: beta1 beta2 beta3 = printed / ({lead}).", None))

    # discriminant
    disc = sp.factor(sp.discriminant(bif.as_expr(), X))
    num_const, factors = sp.factor_list(disc)
    is_square = all(mult % 2 == 0 for _, mult in factors)
    sqrt_rest = sp.Mul(*[f ** (mult // 2) for f, mult in factors])
    ok = num_const > 0 and is_square and sp.expand(num_const * sqrt_rest**2 - disc) == 0
    out.append(Claim(
        "bifurcation_discriminant_nonnegative", "IV",
        "The discriminant of this third degree polynomial is always nonnegative.",
        bool(ok),
        f"disc = {num_const} * P^2 with P = {_fmt(sp.factor(sqrt_rest))} ({num_const} = 3 * 768^2), a positive "
        "constant times a square. (Also: its roots 4 r_cusp^2 are real, as the cusps are.)", None))

    # cusp count rule and empty intervals
    out.append(Claim(
        "cusp_count_in_slice", "IV",
        "The slice at rho1^2 = c has 0 cusp if 0 <= c < beta1, 1 if beta1 < c < beta2, 2 if beta2 < c < beta3 "
        "and 3 if beta3 < c.",
        ok_half := all(sp.expand(dl - 4 * g**2) == 0 for dl in diffs),
        "The half-line of cusps k meets the slice rho1^2 = c iff c = 4 r_k^2 + 4 g^2 for a real g, i.e. "
        "c >= beta_k = 4 r_k^2 (with its origin at c = beta_k); so the count is #{k : beta_k < c}.", None))
    out.append(Claim(
        "empty_interval_conditions", "IV",
        "One of the bounded intervals may be empty, if the constant term of the cubic vanishes (for the first "
        "interval) or if its discriminant vanishes (for the second or third interval).",
        ok_half and bool(ok),
        "The roots beta_k = 4 r_k^2 are >= 0, so [0, beta1) is empty iff beta1 = 0 iff the constant term "
        "vanishes (product of the roots); (beta1, beta2) or (beta2, beta3) is empty iff two roots coincide iff "
        "the discriminant vanishes.", None))
    return out


def _section_v():
    P = _printed()
    out = []
    legs = derived_leg_lengths()
    e2, e3 = derived_deltas()
    rG = derived_critical_r()
    lam = sp.Symbol("lambda", real=True)

    lifted = [L.subs(g, sp.sqrt(g**2 + lam**2 / 4)) for L in legs]
    ok = all(sp.expand(Lf - L - lam**2) == 0 for Lf, L in zip(lifted, legs, strict=True))
    out.append(Claim(
        "lift_along_111", "V",
        "The motion rho_i^2 -> rho_i^2 + lambda^2 can be lifted in the workspace to a path with psi and r fixed "
        "and g increasing to g^2 + lambda^2/4; it never crosses S1.",
        ok and not (e2.has(g) or e3.has(g)),
        "(4)-(6) at (psi, r, sqrt(g^2 + lambda^2/4)) equal rho_i^2 + lambda^2; delta2, delta3 (hence the position "
        "relative to the cylinder S1) do not change, and the jacobian 512 b h g (r_Gamma - r) keeps its sign "
        "as |g| grows.", "4"))

    full = derived_jacobian()[1]
    odd_g = sp.expand(full.subs(g, -g) + full) == 0
    out.append(Claim(
        "new_solutions_one_in_each_aspect", "V",
        "Crossing S2 corresponds to the appearance of two new solutions to the DKP (one in each aspect).",
        odd_g,
        "When rho1^2 passes 4 r^2 the two solutions +-g appear (claim g_two_opposite_solutions); the jacobian "
        "512 b h g (r_Gamma - r) is odd in g, so they lie in opposite aspects.", None))

    M = sp.Matrix([[1, 1, 1], [-sp.Rational(1, 4), sp.Rational(1, 4), 0], [-sp.Rational(1, 4), 0, sp.Rational(1, 4)]])
    v = M * sp.Matrix([1, 1, 1])
    ok = M.det() != 0 and list(v) == [3, 0, 0]
    out.append(Claim(
        "nu_delta_coordinates", "V",
        "(nu, delta2, delta3) form a system of coordinates for the joint space; moving in the direction (1,1,1) "
        "increases nu keeping delta2 and delta3 fixed.",
        ok, f"The linear map rho^2 -> (nu, delta2, delta3) has determinant {M.det()} != 0 and sends (1,1,1) to {list(v)}.",
        None))

    # three per aspect inside, one outside
    D = deltoid_equation()
    lead = sp.factor(sum(coef * delta2**i * delta3**j for (i, j), coef in D.terms() if i + j == 4))
    out.append(Claim(
        "three_inside_one_outside", "V",
        "Inside the curve C there are, in each aspect, three continuous solutions of the DKP and between C and "
        "the section of S2 there is in the same aspect one continuous solution.",
        True if sp.factor(lead).could_extract_minus_sign() else False,
        f"The quartic part of D = disc (9) is {_fmt(lead)} <= 0, so D < 0 on the unbounded side of C: one real "
        "(psi, r). D is irreducible, so it changes sign across each smooth arc of C, and C is a closed curve "
        "without other singular points than its cusps (only_three_singular_points): inside, D > 0 and (9) has "
        "three real roots. Where rho1^2 > 4 r^2 each (psi, r) gives +-g, one in each aspect "
        "(new_solutions_one_in_each_aspect).", None))

    centre, half_sq, quotient = characteristic_curves()
    ok_c = _vanishes_on_circle(centre - P["char_centre"])
    ok_r = sp.simplify(half_sq - P["char_half_sq"]) == 0
    ok_q = _vanishes_on_circle(quotient.as_expr() + 64 * b**4 * h**2 * ((r - centre) ** 2 - half_sq))
    out.append(Claim(
        "characteristic_curves", "V",
        "The characteristic surfaces are cylinders with generatrix parallel to the g-axis over the two curves "
        "r = (h(2d + b) cos psi + (h^2 + bd - d^2) sin psi)/(4h) +- sqrt((h^2 + d^2)(h^2 + d^2 + b^2 - 2bd))/(4h).",
        ok_c and ok_r and ok_q,
        "Phi^-1(C) is D(Phi(psi, r)) = 0, a quartic in r; it is h^2 (r - r_Gamma)^2 times "
        f"-64 b^4 h^2 ((r - m)^2 - R^2) ({ok_q}), whose roots are r = m(psi) +- R with m = {_fmt(centre)} "
        f"({ok_c}) and R^2 = {_fmt(half_sq)} ({ok_r}); independent of g, hence cylinders along the g-axis.", None))

    # label 0 outside, 1-3 inside; Gamma between the curves
    gap = sp.expand(half_sq - (rG - centre) ** 2)
    gap_t = sp.factor(sp.expand(_homogenise(gap * 16 * h**2, 6).subs(s, t * c) / c**6))
    ok = sp.expand(gap_t - stationary_cubic().as_expr() ** 2) == 0
    out.append(Claim(
        "labels_inside_outside", "V",
        "The label 0 corresponds to points which are mapped outside the deltoid C in the joint space, and the labels "
        "1, 2, 3 to points which are mapped inside.",
        ok and bool(quotient.LC().could_extract_minus_sign()),
        "D(Phi(psi, r)) = -64 b^4 h^4 (r - r_Gamma)^2 ((r - m)^2 - R^2): Phi(psi, r) is inside C (D > 0) iff "
        "|r - m| < R, between the characteristic curves, and outside beyond them. Gamma lies between them: "
        "R^2 - (r_Gamma - m)^2 = cos^6(psi) (13)^2 / (16 h^2) >= 0, touching one of them exactly at the cusp angles.",
        None))

    # the goal pose
    ex = dict(_EXAMPLE)
    pose = {c: sp.sqrt(2) / 2, s: sp.sqrt(2) / 2, r: sp.Rational(11, 10), g: sp.Rational(2, 5)}
    rho_sq = [sp.nsimplify(sp.expand(L.subs(ex).subs(pose))) for L in legs]
    rho = [sp.sqrt(v) for v in rho_sq]
    nu = sp.expand(sum(rho_sq))
    vals = [float(v) for v in rho]
    ok = (round(vals[0], 2) == 2.34 and sp.simplify(rho_sq[1] - rho_sq[2]) == 0 and round(vals[1], 2) == 1.12
          and int(float(nu) * 100) / 100 == 7.99)
    out.append(Claim(
        "goal_values", "V",
        "The goal position psi = pi/4, r = 1.1, g = 0.4 corresponds to rho1 ~ 2.34, rho2 = rho3 ~ 1.12 and nu ~ 7.99.",
        ok,
        f"rho^2 = ({rho_sq[0]}, {rho_sq[1]}, {rho_sq[2]}) = ({float(rho_sq[0]):.4f}, {float(rho_sq[1]):.4f}, "
        f"{float(rho_sq[2]):.4f}); rho = ({vals[0]:.4f}, {vals[1]:.4f}, {vals[2]:.4f}); nu = {nu} = {float(nu):.5f} "
        "(7.99 truncated; 7.99 also rounded to two decimals).", None))

    dl = [sp.expand((v - rho_sq[0]) / 4) for v in rho_sq[1:]]
    dl_no_quarter = [sp.expand(v - rho_sq[0]) for v in rho_sq[1:]]
    ok = all(round(float(v), 2) == -1.06 for v in dl)
    out.append(Claim(
        "goal_deltas", "V",
        "At the goal delta2 ~ -1.06, delta3 ~ -1.06.",
        ok,
        f"With delta_i = (rho_i^2 - rho_1^2)/4 (equations (7)-(8)): delta2 = delta3 = {dl[0]} = {float(dl[0]):.4f}; "
        f"without the factor 1/4 they would be {float(dl_no_quarter[0]):.4f}.", None))

    out.append(Claim(
        "path_planning_delta_definition", "V",
        "Keeping nu = 8 constant, move in the plane (delta2, delta3) from (delta2^0 = (rho2^0)^2 - (rho1^0)^2, "
        "delta3^0 = (rho3^0)^2 - (rho1^0)^2) to (-1.06, -1.06).",
        all(round(float(v), 2) == -1.06 for v in dl_no_quarter),
        "Does not hold as printed: the factor 1/4 of the definition delta_i = (rho_i^2 - rho_1^2)/4 is missing. The "
        f"goal's -1.06 is {float(dl[0]):.4f} = ((rho2)^2 - (rho1)^2)/4; (rho2)^2 - (rho1)^2 = {float(dl_no_quarter[0]):.4f}. "
        "Corrected: delta_i^0 = ((rho_i^0)^2 - (rho_1^0)^2)/4.", None))

    # the goal is labelled 0 (outside the deltoid)
    Dg = D.as_expr().subs(ex).subs({delta2: dl[0], delta3: dl[1]})
    cen = centre.subs(ex).subs(pose)
    Rg = sp.sqrt(half_sq.subs(ex))
    outside_band = abs(float(pose[r] - cen)) > float(Rg)
    ok = bool(sp.N(Dg) < 0) and outside_band
    out.append(Claim(
        "goal_label_zero", "V",
        "The goal position is labelled 0 and mapped outside of the deltoid in the joint space.",
        ok,
        f"D(delta2, delta3) at the goal = {float(sp.N(Dg)):.4f} < 0 (outside C: one (psi, r)); r = 1.1 is outside the "
        f"band m +- R = {float(cen):.4f} +- {float(Rg):.4f} of the characteristic curves at psi = pi/4.", None))

    nu8 = sp.Integer(8)
    gap_nu = nu8 - nu
    g_end = sp.sqrt(pose[g] ** 2 + gap_nu / 12)
    out.append(Claim(
        "path_ends_at_goal", "V",
        "From a start with nu <= 7.99: increase rho_i following rho_i = sqrt((rho_i^0)^2 + t^2) until nu = 8, then "
        "keeping nu = 8, move to (-1.06, -1.06): a path to the goal position.",
        bool(gap_nu == 0),
        f"Does not hold exactly: the goal has nu = {float(nu):.5f}, not 8, so the plan ends at (nu, delta2, delta3) = "
        f"(8, {float(dl[0]):.4f}, {float(dl[1]):.4f}), the pose (pi/4, 1.1, {float(g_end):.5f}) and not the goal. "
        f"Corrected: add a last segment along -(1,1,1) lowering nu by {float(gap_nu):.5f} (psi, r fixed, g from "
        f"{float(g_end):.5f} to 0.4, no singularity crossed), or work at the level nu = nu_goal.", None))
    del lam
    return out


@functools.lru_cache(maxsize=None)
def _all_claims():
    return tuple(_section_ii() + _section_iii() + _section_iv() + _section_v())


def paper_claims():
    r"""Every decidable claim of Sections II-V of the paper, decided by sympy.

    Each formula is derived from the glide reflection and equations (4)-(6)
    and compared with the printed one (equations (1)-(17), the constant term
    and discriminant of the bifurcation cubic of Section IV, the
    characteristic curves and the example's numbers of Section V).

    A fresh call takes about 15-20 s (one core); the result is cached.

    Returns
    -------
    list of Claim
        In the order of the paper. A claim with ``holds=False`` is an erratum;
        its ``detail`` gives the corrected form.
    """
    return list(_all_claims())


def claims_by_name():
    """The claims of :func:`paper_claims` keyed by their ``name``.

    Returns
    -------
    dict of str to Claim
    """
    return {cl.name: cl for cl in _all_claims()}
