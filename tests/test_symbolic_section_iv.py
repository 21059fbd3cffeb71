"""Tests of symmetric3rpr.symbolic.section_iv: the claims of Section IV (cusps).

Verdicts and crosschecks are paired as ``tests/symbolic_support.py`` describes.
"""

import re

import numpy as np
import pytest
import sympy as sp
from sympy.parsing.sympy_parser import (
    implicit_multiplication_application,
    parse_expr,
    standard_transformations,
)

from symmetric3rpr import Manipulator
from symmetric3rpr import symbolic as S
from symmetric3rpr.cusps import cusp_radii
from symmetric3rpr.surfaces import cusp_half_lines
from symmetric3rpr.symbolic import section_iv

from .symbolic_support import check_claim, roots13, section_tests, sub

CLAIMS, CROSSCHECKS, crosscheck = section_tests(section_iv)


@crosscheck("cusp_half_lines")
def chk_cusp_half_lines(m):
    g = np.linspace(0, 2, 9)
    lines = cusp_half_lines(m, g)
    steps = lines - lines[:, :1]
    assert np.allclose(steps, steps[..., :1])  # parallel to (1, 1, 1)
    assert np.allclose(lines[:, 0, 0], 4 * cusp_radii(m) ** 2)


@crosscheck("cusp_angle_formula")
def chk_cusp_angle_formula(m):
    K = (m.d**2 - m.b * m.d - m.h**2) / ((m.b - 2 * m.d) * m.h)
    psi = np.arctan(K) / 3 + np.arange(3) * np.pi / 3
    psi = np.sort(np.mod(psi + np.pi / 2, np.pi) - np.pi / 2)
    assert np.allclose(psi, np.sort(np.arctan(roots13(m))))


@crosscheck("triple_solutions_over_cusps")
def chk_triple_solutions_over_cusps(m):
    for psi in m.cusp_angles():
        d2, d3 = m.deltas(psi, m.critical_r(psi))
        co = m.cubic_coefficients(d2, d3)
        tt = np.tan(psi)
        scale = np.abs(co).sum() * (1 + abs(tt)) ** 3
        for k in range(3):  # the cubic and its first two derivatives vanish: a triple root
            assert abs(np.polyval(np.polyder(co, k), tt)) < 1e-9 * scale
        rho1 = 4 * m.critical_r(psi) ** 2 + 1.0
        sol = m.direct_kinematics([rho1, rho1 + 4 * d2, rho1 + 4 * d3])
        real = sol[~np.isnan(sol[:, 0])]
        assert np.allclose(real[:, 0], psi, atol=1e-3) or np.allclose(
            np.abs(real[:, 0]), np.pi / 2, atol=1e-3
        )


@crosscheck("bifurcation_cubic_constant_term")
def chk_bifurcation_cubic_constant_term(m):
    b, d, h = m.b, m.d, m.h
    printed = (
        4
        * h**2
        * (b - 2 * d) ** 2
        * (d**3 - 2 * b * d**2 + h**2 * d + b**2 * d - 2 * b * h**2) ** 2
        * (-(h**2) + 2 * b * d - d**2) ** 2
    )
    lead = 256 * h**4 * (d * d + h * h) * ((d - b) ** 2 + h * h)
    beta = m.bifurcation_values()
    assert np.isclose(np.prod(beta), printed / lead)
    coeffs = [float(c) for c in S.bifurcation_cubic().as_expr().subs(sub(m)).as_poly(S.X).all_coeffs()]
    assert np.allclose(np.sort(np.roots(coeffs).real), beta, rtol=1e-7, atol=1e-10)
    assert np.isclose(coeffs[-1], -printed)


@crosscheck("bifurcation_discriminant_nonnegative")
def chk_bifurcation_discriminant_nonnegative(m):
    rng = np.random.default_rng(7)
    for _ in range(200):
        b, d, h = rng.uniform(0.2, 3), rng.uniform(-3, 4), rng.uniform(0.1, 3)
        beta = Manipulator(b, d, h).bifurcation_values()
        prod = np.prod([(beta[i] - beta[j]) ** 2 for i, j in ((0, 1), (0, 2), (1, 2))])
        assert prod >= 0 and np.all(np.isreal(beta))


@crosscheck("cusp_count_in_slice")
def chk_cusp_count_in_slice(m):
    beta = m.bifurcation_values()
    cuts = np.concatenate([[0.0], (beta[:-1] + beta[1:]) / 2, [beta[-1] + 1]])
    assert list(m.cusp_count(cuts)) == [int(np.sum(beta < c)) for c in cuts]


@crosscheck("empty_interval_conditions")
def chk_empty_interval_conditions(m):
    beta = Manipulator(2.0, 1.0, 0.7).bifurcation_values()  # b = 2d: constant term zero
    assert np.isclose(beta[0], 0.0, atol=1e-12)
    beta = Manipulator(5.0, 3.0, 4.0).bifurcation_values()  # b^2 = d^2 + h^2: a factor of the discriminant
    assert np.min(np.diff(beta)) < 1e-9 * beta.max()


def test_every_claim_of_the_module_has_a_crosscheck():
    assert CLAIMS and set(CLAIMS) == set(CROSSCHECKS)


@pytest.mark.parametrize("name", CLAIMS)
def test_claim(name):
    check_claim(CROSSCHECKS, name)


def _from_tex(text):
    """A sympy expression from the plain LaTeX of discriminant_root_parts (no parser in sympy's core)."""
    for old, new in (
        ("$", " "),
        (r"\cdot", "*"),
        (r"\,", " "),
        (r"\left(", "("),
        (r"\right)", ")"),
        (r"\begin{aligned} Q ={}&", ""),
        (r"\end{aligned}", ""),
        (r"\\ &", " "),
    ):
        text = text.replace(old, new)
    text = re.sub(r"\^\{(\d+)\}", r"**\1", text)
    return parse_expr(
        text,
        transformations=(*standard_transformations, implicit_multiplication_application),
        local_dict={name: sp.Symbol(name, real=True) for name in "bdhQ"},
    )


def test_discriminant_root_parts_rebuild_the_discriminant():
    # The pieces the book prints: P with Q (inline) and Q by powers of b (aligned), read back and
    # multiplied out, give the discriminant of the bifurcation cubic, computed here again.
    inline, aligned = section_iv.discriminant_root_parts()
    assert aligned.count(r"\\") == 4  # Q has degree 4 in b: five lines
    q = _from_tex(aligned)
    p = _from_tex(inline).subs(sp.Symbol("Q", real=True), q)
    cubic = S.bifurcation_cubic()
    disc = sp.discriminant(cubic.as_expr(), cubic.gens[0])
    assert (
        sp.expand(1769472 * p**2 - disc.subs({s: sp.Symbol(s.name, real=True) for s in disc.free_symbols}))
        == 0
    )
    assert sp.Poly(q, *sorted(q.free_symbols, key=str)).total_degree() == 8
