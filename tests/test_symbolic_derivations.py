"""Tests of symmetric3rpr.symbolic.derivations: the derived objects against the package, and the helpers.

The derived formulas (the cubic (9), r_Gamma (11), the parameterisation (12),
the stationary cubic (13), the bifurcation cubic, the characteristic curves) are
evaluated on random rational geometries and compared with the package's numeric
functions (the same checks as the claims' crosschecks, on every geometry); the
helpers are checked against numbers at random angles.
"""

import numpy as np
import pytest
import sympy as sp

from symmetric3rpr import symbolic as S
from symmetric3rpr.singularities import deltoid_rational
from symmetric3rpr.symbolic import derivations as D

from .symbolic_support import GEOMETRIES, MANIPULATORS
from .test_symbolic_section_ii import chk_cubic_in_tan_psi
from .test_symbolic_section_iii import chk_deltoid_parameterisation, chk_jacobian_curve, chk_three_real_cusps
from .test_symbolic_section_iv import chk_bifurcation_cubic_constant_term
from .test_symbolic_section_v import chk_characteristic_curves

ANGLES = np.random.default_rng(3).uniform(-np.pi, np.pi, 5)


@pytest.mark.parametrize("m", MANIPULATORS, ids=[f"b={b},d={d},h={h}" for b, d, h in GEOMETRIES])
def test_package_against_symbolic(m):
    """The package's numeric functions against the derived formulas, on random rational geometries."""
    chk_jacobian_curve(m)
    chk_deltoid_parameterisation(m)
    chk_three_real_cusps(m)
    chk_bifurcation_cubic_constant_term(m)
    chk_characteristic_curves(m)
    chk_cubic_in_tan_psi(m)


def test_exact_rational_geometry():
    """Exact: (12) and (13) at a rational geometry, against the package at the same rational point."""
    b, d, h = GEOMETRIES[0]
    m = MANIPULATORS[0]
    sub = {
        S.b: sp.Rational(b.numerator, b.denominator),
        S.d: sp.Rational(d.numerator, d.denominator),
        S.h: sp.Rational(h.numerator, h.denominator),
    }
    t0 = sp.Rational(3, 7)
    exact = [e.subs(sub).subs(S.t, t0) for e in S.derived_deltoid()]
    assert all(v.is_Rational for v in exact)
    assert np.allclose([float(v) for v in exact], deltoid_rational(m, float(t0)), rtol=1e-13)


def _at(expr, psi, **values):
    """A sympy expression in c = cos psi, s = sin psi (and named symbols) as a float."""
    subs = {D.c: sp.cos(psi), D.s: sp.sin(psi), **{getattr(D, k): v for k, v in values.items()}}
    return complex(sp.N(expr.subs(subs))).real


def test_circle_normal_form_vanishes_exactly_on_identities():
    assert D.vanishes_on_circle(D.c**4 - D.s**4 - D.c**2 + D.s**2)  # (c^2 - s^2)(c^2 + s^2 - 1)
    assert not D.vanishes_on_circle(D.c**2 - D.s**2)
    e = (D.b * D.c**3 + D.s**2 * D.r) / D.h
    nf = D.reduce_circle(e)
    assert sp.degree(nf, D.c) <= 1
    for psi in ANGLES:
        assert np.isclose(_at(nf, psi, b=1.3, h=0.7, r=0.4), _at(e, psi, b=1.3, h=0.7, r=0.4))


def test_homogenise_and_even_to_t():
    e = 1 + D.b * D.c * D.s
    hom = D.homogenise(e, 2)
    assert all(i + j == 2 for (i, j) in sp.Poly(hom, D.c, D.s).monoms())
    in_t = D.even_to_t(e)
    for psi in ANGLES:
        assert np.isclose(_at(hom, psi, b=0.8), _at(e, psi, b=0.8))
        assert np.isclose(float(in_t.subs({D.t: np.tan(psi), D.b: 0.8})), _at(e, psi, b=0.8))
    with pytest.raises(ValueError, match="degree"):
        D.homogenise(1 + D.c, 2)
    with pytest.raises(ValueError, match="even"):
        D.even_to_t(D.c)


def test_constant_ratio_and_positivity():
    p = 3 * D.b * (D.t**2 + D.d)
    assert D.constant_ratio(p, D.t**2 + D.d, D.t) == 3 * D.b
    assert D.constant_ratio(p, D.t + D.d, D.t) is None
    assert D.constant_ratio(p, 0, D.t) is None
    assert D.positive_when_admissible(D.b * (D.d**2 + D.h**2) * ((D.d - D.b) ** 2 + D.h**2) / D.h**2)
    assert not D.positive_when_admissible(D.d * D.b)
    assert not D.positive_when_admissible(D.h * D.b)
    assert D.quartic_part(sp.Poly(D.delta2**4 + D.delta2 * D.delta3 + 1, D.delta2, D.delta3)) == D.delta2**4
