r"""Claims of Section IV (cusps): the half-lines of cusps, equation (14) and the bifurcation cubic."""

from __future__ import annotations

import functools
import operator

import sympy as sp

from ._registry import claim
from .derivations import (
    b,
    bifurcation_cubic,
    d,
    delta2,
    delta3,
    derived_critical_r,
    derived_cubic,
    derived_deltoid,
    derived_leg_lengths,
    even_to_t,
    g,
    h,
    positive_when_admissible,
    printed,
    stationary_cubic,
    t,
    tex,
    u0,
)

ADMISSIBLE = r"all $b > 0$, $h \ne 0$"


def _half_line_steps():
    """rho_i^2(psi, r, g) - rho_i^2(psi, r, 0) for i = 1, 2, 3."""
    return [sp.expand(L - L.subs(g, 0)) for L in derived_leg_lengths()]


@claim(
    "IV",
    r"The singular surface $S_1$ has three half-lines of cusps, all parallel to $(1,1,1)$; the origin of "
    r"each corresponds to $g = 0$, with $\rho_1^2 = 4r_\mathrm{cusp}^2$.",
    method="proof",
    scope=ADMISSIBLE,
)
def cusp_half_lines():
    ok = all(step - 4 * g**2 == 0 for step in _half_line_steps())
    found = (
        r"Along the line $(\psi_\mathrm{cusp}, r_\mathrm{cusp}, g)$ of $\Sigma_1$, "
        r"$\rho_i^2(g) - \rho_i^2(0) = 4g^2$ for $i = 1, 2, 3$: the image is the half-line from the point at "
        r"$g = 0$ ($\rho_1^2 = 4r_\mathrm{cusp}^2$) in the direction $(1,1,1)$, covered twice ($g$ and $-g$)."
    )
    return ok, found


@functools.lru_cache(maxsize=None)
def _tan3psi_numerator():
    """The numerator of tan(3 psi) - K in t = tan psi."""
    return sp.expand(sp.numer(sp.together((3 * t - t**3) / (1 - 3 * t**2) - printed()["tan3psi"])))


@claim(
    "IV",
    r"$\psi_\mathrm{cusp} = \frac{1}{3}\arctan\frac{d^2 - bd - h^2}{(b - 2d)h} + \frac{k\pi}{3} "
    r"\pmod \pi$, $k = 0, 1, 2$.",
    method="proof",
    scope=ADMISSIBLE + r", $b \ne 2d$ (for $b = 2d$ read $\arctan\infty = \pi/2$)",
    equation="14",
)
def cusp_angle_formula():
    st = stationary_cubic().as_expr()
    ratio = sp.cancel(_tan3psi_numerator() / st)
    res = sp.factor(sp.resultant(st, 1 - 3 * t**2, t))
    disc = sp.discriminant(st, t)
    ok = (
        ratio.is_number
        and ratio != 0
        and positive_when_admissible(disc)
        and positive_when_admissible(sp.cancel(res / (b - 2 * d) ** 2))
    )
    found = (
        rf"Proof for every geometry: the numerator of $\tan 3\psi - K$ in $t = \tan\psi$ is ${tex(ratio)}$ "
        rf"times (13); the resultant of (13) and $1 - 3t^2$ is ${tex(res)} \ne 0$ for $b \ne 2d$, so "
        r"$\tan 3\psi$ is defined at each root of (13), and each root $\psi_k$ satisfies "
        r"$3\psi_k \equiv \arctan K \pmod \pi$, i.e. $\psi_k \equiv \arctan(K)/3 + k\pi/3 \pmod \pi$ for some "
        r"$k \in \{0, 1, 2\}$. These are three distinct classes mod $\pi$, and (13) has three distinct real "
        r"roots ($\operatorname{disc} > 0$): each $k$ is one cusp."
    )
    return ok, found


@claim(
    "IV",
    r"Over each of these cusps there are two triple solutions of the DKP, corresponding to opposite "
    r"values of $g$.",
    method="proof",
    scope=ADMISSIBLE,
)
def triple_solutions_over_cusps():
    dd = derived_deltoid()
    cub = derived_cubic().as_expr()
    C9 = sp.Poly(sp.numer(sp.together(cub.subs({delta2: dd[0].subs(t, u0), delta3: dd[1].subs(t, u0)}))), t)
    quo, rest = sp.div(C9, sp.Poly((t - u0) ** 2, t))
    st = stationary_cubic().as_expr().subs(t, u0)
    ratio = sp.cancel(quo.as_expr().subs(t, u0) / st)
    ok = rest.is_zero and not ratio.has(u0) and ratio != 0
    found = (
        r"At the point of $C$ of parameter $t_0$, (9) is divisible by $(t - t_0)^2$; the remaining linear "
        rf"factor vanishes at $t_0$ iff ${tex(sp.factor(ratio))} \cdot (13)(t_0) = 0$: over a cusp $t_0$ is a "
        r"triple root, and $g = \pm\sqrt{\rho_1^2/4 - r_\mathrm{cusp}^2}$ gives two opposite triple "
        r"solutions ($g \ne 0$ off the origin of the half-line)."
    )
    return ok, found


@claim(
    "IV",
    r"These three values for $\rho_1^2$ are the roots of a third degree polynomial whose constant term is "
    r"$4h^2(-2d + b)^2(d^3 - 2bd^2 + h^2d + b^2d - 2bh^2)^2(-h^2 + 2bd - d^2)^2$.",
    method="proof",
    scope=ADMISSIBLE,
)
def bifurcation_cubic_constant_term():
    coeffs = bifurcation_cubic().all_coeffs()
    lead = sp.factor(coeffs[0])
    ratio = sp.cancel(coeffs[-1] / printed()["bif_const"])
    found = (
        rf"$4r_\Gamma^2 = {tex(even_to_t(4 * derived_critical_r() ** 2))}$; its resultant with (13), made "
        rf"primitive over $\mathbb{{Z}}[b, d, h]$, is a cubic with leading coefficient ${tex(lead)}$ and "
        rf"constant term ${tex(ratio)}$ times the printed one. A constant term is only defined up to the "
        r"normalisation: the printed one is exactly that of the primitive cubic with the negative leading "
        rf"coefficient ${tex(-lead)}$. Independent of it: $\beta_1\beta_2\beta_3 = $ printed $/\,({tex(lead)})$."
    )
    return ratio in (1, -1), found


@functools.lru_cache(maxsize=None)
def _bifurcation_discriminant():
    """(constant, square root P, the discriminant) of the bifurcation cubic; P is None unless it is constant * P^2."""
    disc = sp.Poly(sp.discriminant(bifurcation_cubic()), b, d, h)
    const, factors = disc.sqf_list()  # square-free decomposition: a square iff every multiplicity is even
    if any(mult % 2 for _, mult in factors):
        return const, None, disc
    root = functools.reduce(operator.mul, [f ** (mult // 2) for f, mult in factors], sp.Poly(1, b, d, h))
    return const, root, disc


@functools.lru_cache(maxsize=None)
def _discriminant_root_factors():
    """(constant, the factors of low degree with their multiplicities, the octic Q) of P over Q."""
    _, root, _ = _bifurcation_discriminant()
    const, factors = sp.factor_list(root.as_expr())
    factors = sorted(factors, key=lambda fm: sp.Poly(fm[0], b, d, h).total_degree())
    *small, (q, q_mult) = factors
    if q_mult != 1 or sp.Poly(q, b, d, h).total_degree() != 8:
        raise RuntimeError("the bifurcation discriminant's root no longer has one octic factor")
    return const, small, q


def _factor_tex(f, m):
    base = tex(f) if f.is_Symbol else rf"\left({tex(f)}\right)"
    return base if m == 1 else f"{base}^{{{m}}}"


def discriminant_root_parts():
    r"""The square root :math:`P` of the bifurcation cubic's discriminant, in parts a page can hold.

    :math:`P` factors over :math:`\mathbb{Q}` into a power of :math:`h`, five factors of low
    degree and one octic :math:`Q`; printed whole, it is one formula about 2,600 px wide.

    Returns
    -------
    (str, str)
        Markdown of :math:`P` written with :math:`Q` (two inline formulas, with a space between
        them where a line may break), and LaTeX of :math:`Q` by powers of :math:`b`, one line
        per power (an ``aligned`` block, for a display).
    """
    const, small, q = _discriminant_root_factors()
    parts = [_factor_tex(f, m) for f, m in small]
    if const != 1:
        parts.insert(0, tex(const))
    half = (len(parts) + 1) // 2
    inline = f"${' '.join(parts[:half])}$ $\\cdot {' '.join(parts[half:])}\\,Q$"
    rows = []
    for (k,), coeff in zip(sp.Poly(q, b).monoms(), sp.Poly(q, b).coeffs(), strict=True):
        negative = sp.Poly(coeff, d, h).LC() < 0  # the sign it is written with (layout only)
        c = sp.factor(-coeff if negative else coeff)
        power = "" if k == 0 else " b" if k == 1 else f" b^{{{k}}}"
        term = (rf"\left({tex(c)}\right)" if c.is_Add and k else tex(c)) + power
        rows.append(("- " if negative else "" if not rows else "+ ") + term)
    aligned = r" \\ &".join(rows)
    return inline, rf"\begin{{aligned}} Q ={{}}& {aligned} \end{{aligned}}"


@claim(
    "IV",
    "The discriminant of this third degree polynomial is always nonnegative.",
    method="proof",
    scope=ADMISSIBLE,
)
def bifurcation_discriminant_nonnegative():
    const, root, disc = _bifurcation_discriminant()
    ok = const > 0 and root is not None and (root**2 * const - disc).is_zero
    found = (
        rf"$\operatorname{{disc}} = {tex(const)}\,P^2$ ($= 3\,(768P)^2$) with $P =$ "
        rf"{discriminant_root_parts()[0]}, $Q$ an irreducible polynomial of degree 8 (in full in "
        r"*Checking the paper*, Section IV): a positive constant times a square."
    )
    return ok, found


@claim(
    "IV",
    r"The slice at $\rho_1^2 = c$ has 0 cusp if $0 \le c < \beta_1$, 1 if $\beta_1 < c < \beta_2$, 2 if "
    r"$\beta_2 < c < \beta_3$ and 3 if $\beta_3 < c$.",
    method="proof",
    scope=ADMISSIBLE + r", $b \ne 2d$ (for $b = 2d$ one cusp is at $\psi = \pi/2$)",
)
def cusp_count_in_slice():
    half_lines = all(step - 4 * g**2 == 0 for step in _half_line_steps())
    bif = bifurcation_cubic()
    cubic = bif.degree() == 3 and positive_when_admissible(bif.LC())
    found = (
        r"Proof: the only cusps of $S_1$ are on the three half-lines (claim `cusp_half_lines`); half-line $k$ "
        r"has $\rho_1^2 = 4r_k^2 + 4g^2$, so it meets the slice $\rho_1^2 = c$ iff $c \ge 4r_k^2$. The "
        r"bifurcation cubic is the resultant in $t$ of (13) and $X - 4r_\Gamma(t)^2$, of degree 3 in $X$ with "
        rf"leading coefficient ${tex(sp.factor(bif.LC()))} > 0$, so its roots $\beta_1 \le \beta_2 \le \beta_3$ "
        r"are the three $4r_k^2$ and the count is $\#\{k : \beta_k < c\}$."
    )
    return half_lines and cubic, found


@claim(
    "IV",
    "One of the bounded intervals may be empty, if the constant term of the cubic vanishes (for the first "
    "interval) or if its discriminant vanishes (for the second or third interval).",
    method="proof",
    scope=ADMISSIBLE + r"; witnesses $b = 2d$ and $(b, d, h) = (5, 3, 4)$",
)
def empty_interval_conditions():
    bif = bifurcation_cubic()
    const = bif.all_coeffs()[-1]
    _, root, _ = _bifurcation_discriminant()
    first_empty = sp.factor(const.subs(d, b / 2)) == 0
    witness = {b: 5, d: 3, h: 4}
    second_empty = root.as_expr().subs(witness) == 0 and const.subs(witness) != 0
    found = (
        r"The roots $\beta_k = 4r_k^2$ are real and $\ge 0$, so $[0, \beta_1)$ is empty iff $\beta_1 = 0$ iff "
        r"the constant term (the product of the roots, up to the leading coefficient) vanishes; "
        r"$(\beta_1, \beta_2)$ or $(\beta_2, \beta_3)$ is empty iff two roots coincide iff the discriminant "
        r"vanishes. Both happen: for $b = 2d$ the constant term is 0, and for $(b, d, h) = (5, 3, 4)$ "
        r"($b^2 = d^2 + h^2$, a factor of $P$) the discriminant is 0 with a nonzero constant term."
    )
    return first_empty and second_empty, found
