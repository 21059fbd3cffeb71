"""Helpers of the tests of symmetric3rpr.symbolic (tests/test_symbolic_*.py).

Each section's test module registers, with ``@crosscheck(name)`` in its own
``CROSSCHECKS``, the independent numeric check of every claim its section module
decides (with the package, on random rational geometries or on the paper's
example). ``manipulator_for(name)`` picks the geometry a claim's check runs on.

In each section's test module, every claim the section module decides is compared
with the expected verdict (an erratum is listed in ``ERRATA`` and must give its
correction), and its crosscheck checks the same statement or, for an erratum, its
correction.
"""

from fractions import Fraction

import numpy as np
import sympy as sp

from symmetric3rpr import Manipulator
from symmetric3rpr import symbolic as S

#: The claims that do not hold as printed (errata), over every section.
ERRATA = {
    "s1_is_cylinder_in_joint_space",
    "lift_along_111",
    "path_planning_delta_definition",
    "path_ends_at_goal",
}

RNG = np.random.default_rng(20240611)


def _rational_geometries(n=4):
    """Random rational geometries (b > 0, d, h != 0, either sign of h), as Fractions."""
    out = []
    while len(out) < n:
        b = Fraction(int(RNG.integers(3, 30)), 10)
        d = Fraction(int(RNG.integers(-20, 35)), 10)
        h = Fraction(int(RNG.integers(1, 30)), 10) * int(RNG.choice([-1, 1]))
        if b != 2 * d:
            out.append((b, d, h))
    return out


GEOMETRIES = _rational_geometries()
MANIPULATORS = [Manipulator(float(b), float(d), float(h)) for b, d, h in GEOMETRIES]
PSI = np.linspace(-np.pi / 2, np.pi / 2, 41)[1:-1] + 0.013


def crosscheck_registry():
    """A dict of checks and the decorator ``crosscheck(name)`` that registers a check in it."""
    checks = {}

    def crosscheck(name):
        def register(fn):
            assert name not in checks, name
            checks[name] = fn
            return fn

        return register

    return checks, crosscheck


def section_tests(module):
    """The claims of a section's ``module`` and a fresh registry for its crosschecks.

    Returns ``(claims, checks, crosscheck)``: :func:`section_claims` and :func:`crosscheck_registry`.
    """
    return (section_claims(module), *crosscheck_registry())


def section_claims(module):
    """The names of the registered claims whose deciding function is defined in ``module`` (without deciding them)."""
    return [
        n for n in S.registered() if getattr(getattr(module, n, None), "__module__", None) == module.__name__
    ]


def manipulator_for(name):
    """The geometry the crosscheck of the claim ``name`` runs on."""
    return MANIPULATORS[sum(map(ord, name)) % len(MANIPULATORS)]


def check_claim(checks, name):
    """The verdict of claim ``name`` is the expected one, and its crosscheck (in ``checks``) passes."""
    cl = S.verdict(name)
    assert cl.holds is (name not in ERRATA), cl.detail
    if not cl.holds:
        assert "Corrected" in cl.detail  # the corrected form is given
    checks[name](manipulator_for(name))


def sub(m):
    return {S.b: m.b, S.d: m.d, S.h: m.h}


def lamb(expr, *args):
    return sp.lambdify(args, expr, "numpy")


def deltoid_D(m):
    """The implicit equation of C, disc (9), as a numeric function of (delta2, delta3)."""
    return lamb(S.deltoid_equation().as_expr().subs(sub(m)), S.delta2, S.delta3)


def roots13(m):
    """The real roots of the stationary cubic (13) for ``m``, sorted."""
    coeffs = [float(c) for c in S.stationary_cubic().as_expr().subs(sub(m)).as_poly(S.t).all_coeffs()]
    return np.sort(np.roots(coeffs).real)
