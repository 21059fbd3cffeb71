r"""Claims of Section IV (cusps): the half-lines of cusps, equation (14) and the bifurcation cubic."""

from __future__ import annotations

import functools
import operator

import sympy as sp

from ._registry import claim, scope_names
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

__getattr__ = scope_names("ADMISSIBLE")  # the scopes' words, now in claims.toml


def _half_line_steps():
    """rho_i^2(psi, r, g) - rho_i^2(psi, r, 0) for i = 1, 2, 3."""
    return [sp.expand(L - L.subs(g, 0)) for L in derived_leg_lengths()]


@claim
def cusp_half_lines():
    ok = all(step - 4 * g**2 == 0 for step in _half_line_steps())
    return ok


@functools.lru_cache(maxsize=None)
def _tan3psi_numerator():
    """The numerator of tan(3 psi) - K in t = tan psi."""
    return sp.expand(sp.numer(sp.together((3 * t - t**3) / (1 - 3 * t**2) - printed()["tan3psi"])))


@claim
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
    return ok, {"ratio": tex(ratio), "res": tex(res)}


@claim
def triple_solutions_over_cusps():
    dd = derived_deltoid()
    cub = derived_cubic().as_expr()
    C9 = sp.Poly(sp.numer(sp.together(cub.subs({delta2: dd[0].subs(t, u0), delta3: dd[1].subs(t, u0)}))), t)
    quo, rest = sp.div(C9, sp.Poly((t - u0) ** 2, t))
    st = stationary_cubic().as_expr().subs(t, u0)
    ratio = sp.cancel(quo.as_expr().subs(t, u0) / st)
    ok = rest.is_zero and not ratio.has(u0) and ratio != 0
    return ok, {"ratio": tex(sp.factor(ratio))}


@claim
def bifurcation_cubic_constant_term():
    coeffs = bifurcation_cubic().all_coeffs()
    lead = sp.factor(coeffs[0])
    ratio = sp.cancel(coeffs[-1] / printed()["bif_const"])
    return ratio in (1, -1), {
        "four_r_gamma_sq": tex(even_to_t(4 * derived_critical_r() ** 2)),
        "lead": tex(lead),
        "ratio": tex(ratio),
        "minus_lead": tex(-lead),
    }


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


@claim
def bifurcation_discriminant_nonnegative():
    const, root, disc = _bifurcation_discriminant()
    ok = const > 0 and root is not None and (root**2 * const - disc).is_zero
    return ok, {"const": tex(const), "p": discriminant_root_parts()[0]}


@claim
def cusp_count_in_slice():
    half_lines = all(step - 4 * g**2 == 0 for step in _half_line_steps())
    bif = bifurcation_cubic()
    cubic = bif.degree() == 3 and positive_when_admissible(bif.LC())
    return half_lines and cubic, {"lead": tex(sp.factor(bif.LC()))}


@claim
def empty_interval_conditions():
    bif = bifurcation_cubic()
    const = bif.all_coeffs()[-1]
    _, root, _ = _bifurcation_discriminant()
    first_empty = sp.factor(const.subs(d, b / 2)) == 0
    witness = {b: 5, d: 3, h: 4}
    second_empty = root.as_expr().subs(witness) == 0 and const.subs(witness) != 0
    return first_empty and second_empty
