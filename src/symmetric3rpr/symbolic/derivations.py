r"""The paper's objects derived again with sympy, and its formulas as printed (Sections II-V).

Each formula is *derived* here from the definition of the glide reflection
(Section II) and from equations (4)-(6); :func:`~symmetric3rpr.symbolic.derivations.printed` transcribes the
formulas as the paper prints them. The claims (:mod:`symmetric3rpr.symbolic`)
compare the two.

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

Every derivation is cached (:func:`functools.lru_cache`), so claims that share
one pay for it once.
"""

from __future__ import annotations

import functools

import sympy as sp

__all__ = [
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
X, Y, Z = sp.symbols(
    "X Y Z", real=True
)  # rho_1^2, rho_2^2, rho_3^2; X is also the unknown of the bifurcation cubic
u0 = sp.symbols("t0", real=True)
CIRCLE = c**2 + s**2 - 1
EXAMPLE = {b: 1, d: 0, h: 1}


# ----------------------------------------------------------------- helpers
def circle_normal_form(expr):
    r"""Numerator of ``expr`` reduced modulo c^2 + s^2 - 1 (zero iff expr vanishes for all psi).

    A polynomial with integer coefficients (its own numerator) is reduced in
    sympy's polynomial arithmetic, :math:`c^{2k} \to (1 - s^2)^k`, which is its
    remainder modulo the circle (monic in c); anything else goes through
    ``together`` and ``rem``. Both give the same normal form.
    """
    poly = _integer_poly(expr)
    if poly is not None:
        return _reduce_integer_poly(poly).as_expr()
    num = sp.numer(sp.together(sp.expand(expr)))
    return sp.expand(sp.rem(sp.expand(num), CIRCLE, c))


def _integer_poly(expr):
    """``expr`` as a Poly over the integers in (c, s, its other symbols), or None if it is not one."""
    others = sorted(sp.sympify(expr).free_symbols - {c, s}, key=str)
    try:
        poly = sp.Poly(expr, c, s, *others)
    except sp.PolynomialError:
        return None
    return poly if poly.domain.is_ZZ else None


def _reduce_integer_poly(poly):
    """The remainder of a Poly in (c, s, ...) modulo c^2 + s^2 - 1 in c: c^(2k) -> (1 - s^2)^k."""
    out = {}
    for (i, j, *rest), coeff in poly.terms():
        k, odd = divmod(i, 2)
        for m in range(k + 1):
            key = (odd, j + 2 * m, *rest)
            out[key] = out.get(key, 0) + coeff * (-1) ** m * sp.binomial(k, m)
    return sp.Poly.from_dict({key: v for key, v in out.items() if v}, *poly.gens, domain=poly.domain)


def composition_vanishes_on_circle(poly, values):
    """Whether ``poly`` (a Poly) at ``values`` (integer polynomials in c, s, ..., one per generator) vanishes for every psi.

    Computed in exact polynomial arithmetic (powers of each value cached), then
    reduced modulo c^2 + s^2 - 1: the same verdict as
    ``vanishes_on_circle(poly.as_expr().subs(...))``, without expanding the substitution as an expression.
    """
    if len(values) != len(poly.gens):
        raise ValueError(f"values must give one polynomial per generator of poly, got {len(values)}")
    others = sorted(
        set().union(*(sp.sympify(v).free_symbols for v in values), poly.free_symbols_in_domain) - {c, s},
        key=str,
    )
    gens = (c, s, *others)
    vals = [sp.Poly(v, *gens) for v in values]
    powers = [{0: sp.Poly(1, *gens)} for _ in vals]
    acc = sp.Poly(0, *gens)
    for monom, coeff in poly.terms():
        term = sp.Poly(coeff, *gens)
        for k, e in enumerate(monom):
            if e not in powers[k]:
                powers[k][e] = vals[k] ** e
            term = term * powers[k][e]
        acc += term
    return _reduce_integer_poly(acc).is_zero


def vanishes_on_parameterisation(poly, curve):
    r"""Whether the polynomial ``poly`` (a Poly in two variables) vanishes on the rational curve ``curve``.

    ``curve`` is a pair of rational functions of t with one common denominator q;
    the test is that :math:`q^n \, P(x/q, y/q)`, with n the total degree of P,
    is the zero polynomial (exact polynomial arithmetic, no ``cancel``).
    """
    (nx, qx), (ny, qy) = (sp.fraction(sp.together(e)) for e in curve)
    q = sp.lcm(qx, qy)
    px, py, pq = (sp.Poly(sp.expand(e), t) for e in (nx * sp.cancel(q / qx), ny * sp.cancel(q / qy), q))
    n = poly.total_degree()
    acc = sp.Poly(0, t, domain=px.domain)
    for (i, j), coeff in poly.terms():
        acc += px**i * py**j * pq ** (n - i - j) * coeff
    return acc.is_zero


def reduce_circle(expr):
    """Normal form modulo c^2 + s^2 - 1 of a polynomial in (c, s) (coefficients may be fractions in b, d, h)."""
    return sp.expand(sp.rem(sp.expand(expr), CIRCLE, c))


def vanishes_on_circle(expr):
    """Whether ``expr`` (a rational function of c, s) vanishes for every psi."""
    return circle_normal_form(expr) == 0


def homogenise(expr, degree):
    """Multiply the terms of lower degree in (c, s) by powers of c^2 + s^2, to the given parity-matched degree."""
    poly = sp.Poly(sp.expand(expr), c, s)
    out = 0
    for (i, j), coeff in poly.terms():
        k, rest = divmod(degree - i - j, 2)
        if rest or k < 0:
            raise ValueError(f"degree must match the parity of every term, got a term c^{i} s^{j}")
        out += coeff * c**i * s**j * (c**2 + s**2) ** k
    return sp.expand(out)


def even_to_t(expr):
    """Rewrite an expression even in (c, s) as a rational function of t = tan psi."""
    e = sp.expand(sp.expand(expr).subs(s, t * c))
    out = 0
    for (k,), coeff in sp.Poly(e, c).terms():
        if k % 2:
            raise ValueError("expression must be even in (cos psi, sin psi)")
        out += coeff / (1 + t**2) ** (k // 2)
    return sp.factor(sp.together(out))


def constant_ratio(p, q, *gens):
    """p / q if it is a nonzero constant with respect to ``gens``, else None."""
    if sp.expand(q) == 0:
        return None
    ratio = sp.cancel(sp.together(p / q))
    if ratio == 0 or any(ratio.has(v) for v in gens):
        return None
    return sp.factor(ratio)


def tex(expr):
    """LaTeX of a sympy expression (or of a number), for the claims' found results."""
    return sp.latex(expr)


def tex_inline_pieces(expr):
    """Markdown of a long expression as two inline formulas, cut at the top-level sign nearest
    its middle (``"$a + b$ $- c$"``), so that a line of the page may break between them: an
    inline formula does not break, and one wider than the column overflows it."""
    text = sp.latex(expr)
    depth, cuts = 0, []
    for i, ch in enumerate(text):
        depth += (ch in "{(") - (ch in "})")
        if depth == 0 and text[i : i + 3] in (" + ", " - "):
            cuts.append(i)
    if not cuts:
        return f"${text}$"
    cut = min(cuts, key=lambda i: abs(i - len(text) / 2))
    return f"${text[:cut]}$ ${text[cut + 1 :]}$"


def positive_when_admissible(expr):
    """Whether a rational function of (b, d, h) is visibly > 0 for every b > 0, h != 0 (real d).

    Each factor of its numerator and denominator must be a positive constant, a
    power of b, an even power of h, or h^2 plus a square (such as d^2 + h^2 or
    (d - b)^2 + h^2). False means "not shown".
    """
    return all(_positive_polynomial(part) for part in sp.fraction(sp.factor(expr)))


def _positive_polynomial(expr):
    const, factors = sp.factor_list(expr)
    if not const > 0:
        return False
    for f, mult in factors:
        if f == b or (f == h and mult % 2 == 0):
            continue
        rest = sp.factor(f - h**2)
        square = (
            rest == 0
            or (rest.is_Pow and rest.exp % 2 == 0)
            or (
                rest.is_Mul and all(x.is_Pow and x.exp % 2 == 0 or (x.is_number and x > 0) for x in rest.args)
            )
        )
        if not square:
            return False
    return True


def quartic_part(poly):
    """The homogeneous part of degree 4 of a Poly in (delta2, delta3), as an expression."""
    return sp.factor(sum(coef * delta2**i * delta3**j for (i, j), coef in poly.terms() if i + j == 4))


# ----------------------------------------------------------------- derived objects
@functools.lru_cache(maxsize=None)
def glide_reflection():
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
    S = glide_reflection()
    out = []
    for A in ((0, 0), (b, 0), (d, h)):
        v = S(A) - sp.Matrix(A)
        out.append(reduce_circle((v.T * v)[0]))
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
    return tuple(sp.expand(sp.rem(sp.expand((ri - r1) / 4), CIRCLE, c)) for ri in (r2, r3))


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
    cubic = sp.Poly(sp.expand(homogenise(res, 3).subs(s, t * c) / c**3), t)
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
    return (sp.expand(sp.rem(phi_det, CIRCLE, c)), sp.expand(sp.rem(full_det, CIRCLE, c)))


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
    return sp.expand(circle_normal_form(-a0) / sp.factor(a1))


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
    return tuple(even_to_t(e.subs(r, rG)) for e in (e2, e3))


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
    four_r2 = even_to_t(4 * derived_critical_r() ** 2)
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
    F = circle_normal_form(deltoid_equation().as_expr().subs({delta2: e2, delta3: e3}))
    q = sp.Poly(sp.expand((h * (r - derived_critical_r())) ** 2), r)
    quotient, rest = sp.div(sp.Poly(F, r), q)
    if circle_normal_form(rest.as_expr()) != 0:
        raise ArithmeticError("D o Phi is not divisible by (r - r_Gamma)^2")
    quotient = sp.Poly(circle_normal_form(quotient.as_expr()), r)
    a2, a1, a0 = quotient.all_coeffs()
    centre = sp.expand(-a1 / (2 * a2))
    half_width_sq = sp.factor(reduce_circle(centre**2 - a0 / a2))
    return centre, half_width_sq, quotient


@functools.lru_cache(maxsize=None)
def s2_resultant():
    """Resultant in t of (9) and the equation for 4 r^2 (Section III-B), as a Poly in delta2."""
    cubic = derived_cubic().as_expr()
    eq = sp.expand(
        X * b**2 * (1 + t**2) - (delta2**2 * (1 + t**2) ** 2 - 2 * delta2 * b**2 * (1 + t**2) + b**4)
    )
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
    quotient, rest = sp.div(s2_resultant(), sp.Poly(delta2**2, delta2))
    if not rest.is_zero:
        raise ArithmeticError("the resultant is not divisible by delta2^2")
    expr = quotient.as_expr().subs({delta2: (Y - X) / 4, delta3: (Z - X) / 4})
    return sp.Poly(sp.expand(expr), X, Y, Z)


# ----------------------------------------------------------------- printed formulas
@functools.lru_cache(maxsize=None)
def printed():
    """The paper's formulas, transcribed (c = cos psi, s = sin psi, t = tan psi)."""
    return {
        "rho": (4 * (r**2 + g**2), 4 * ((b * c - r) ** 2 + g**2), 4 * ((d * c + h * s - r) ** 2 + g**2)),
        "delta": (-2 * b * c * r + b**2 * c**2, (d * c + h * s) ** 2 - 2 * r * (d * c + h * s)),
        "cubic": delta2 * h * t**3
        + (b * h**2 - b * delta3 + delta2 * d) * t**2
        + (2 * b * d * h - b**2 * h + delta2 * h) * t
        - b * delta3
        + delta2 * d
        + b * d**2
        - b**2 * d,
        "r": (b * c - delta2 / (b * c)) / 2,
        "critical_r": c / h * ((h**2 + b * d - d**2) * c * s + (2 * d - b) * h * c**2 + (b - d) * h),
        "deltoid": (
            b
            * ((2 * d - b) * h * t**2 + (2 * d**2 - 2 * b * d - 2 * h**2) * t + (b - 2 * d) * h)
            / ((1 + t**2) ** 2 * h),
            (h * t + d) ** 2 * (h * t**2 + 2 * (d - b) * t - h) / ((1 + t**2) ** 2 * h),
        ),
        "stationary": (b - 2 * d) * h * t**3
        + 3 * (h**2 - d**2 + d * b) * t**2
        + 3 * h * (2 * d - b) * t
        + d**2
        - d * b
        - h**2,
        "stationary_disc": 108 * (d**2 + h**2) ** 2 * ((d - b) ** 2 + h**2) ** 2,
        "tan3psi": (d**2 - b * d - h**2) / ((b - 2 * d) * h),
        "four_r2": delta2**2 * (1 + t**2) / b**2 - 2 * delta2 + b**2 / (1 + t**2),
        "bif_const": 4
        * h**2
        * (-2 * d + b) ** 2
        * (d**3 - 2 * b * d**2 + h**2 * d + b**2 * d - 2 * b * h**2) ** 2
        * (-(h**2) + 2 * b * d - d**2) ** 2,
        "char_centre": (h * (2 * d + b) * c + (h**2 + b * d - d**2) * s) / (4 * h),
        "char_half_sq": (h**2 + d**2) * (h**2 + d**2 + b**2 - 2 * b * d) / (16 * h**2),
        "sigma1_example": -c * (-1 - s * c + c**2),
    }


@functools.lru_cache(maxsize=None)
def example_goal():
    r"""The goal pose of Section V, :math:`(\psi, r, g) = (\pi/4, 1.1, 0.4)` for :math:`b = h = 1, d = 0`, exactly.

    Returns
    -------
    dict
        ``pose`` (substitution for c, s, r, g), ``rho_sq`` (the three
        :math:`\rho_i^2` by (4)-(6)), ``nu`` (their sum), ``deltas``
        (:math:`(\rho_i^2 - \rho_1^2)/4` of (7)-(8)) and ``deltas_no_quarter``
        (:math:`\rho_i^2 - \rho_1^2`, the formula printed in the planning recipe).
    """
    pose = {c: sp.sqrt(2) / 2, s: sp.sqrt(2) / 2, r: sp.Rational(11, 10), g: sp.Rational(2, 5)}
    rho_sq = tuple(sp.nsimplify(sp.expand(L.subs(EXAMPLE).subs(pose))) for L in derived_leg_lengths())
    return {
        "pose": pose,
        "rho_sq": rho_sq,
        "nu": sp.expand(sum(rho_sq)),
        "deltas": tuple(sp.expand((v - rho_sq[0]) / 4) for v in rho_sq[1:]),
        "deltas_no_quarter": tuple(sp.expand(v - rho_sq[0]) for v in rho_sq[1:]),
    }
