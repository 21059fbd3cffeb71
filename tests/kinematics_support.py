"""An independent counter of the direct kinematics, and the distance of a point to the curve C.

The counter decides the number of real roots of the cubic (9) by the sign of its discriminant in
exact rational arithmetic (the joint point's floats and the geometry's floats as fractions), and
then finds those roots with 60 significant digits (mpmath) to tell, root by root, whether
:math:`g^2 = \\rho_1^2/4 - r^2` (equation (4), r from (7) or (8)) is positive. Nothing in it comes
from the package.
"""

from fractions import Fraction

import mpmath as mp
import numpy as np

from symmetric3rpr.singularities import critical_r, cusp_angles

DIGITS = 60


def paper_cubic(b, d, h, d2, d3):
    """The coefficients of (9) in t = tan psi, highest first, written out from the paper: in the
    number type of the arguments (floats, fractions, sympy rationals), independent of the package."""
    return (
        d2 * h,
        b * h * h - b * d3 + d2 * d,
        2 * b * d * h - b * b * h + d2 * h,
        -b * d3 + d2 * d + b * d * d - b * b * d,
    )


def cubic_discriminant(c3, c2, c1, c0):
    """The discriminant of c3 t^3 + c2 t^2 + c1 t + c0 (of its homogeneous form when c3 = 0)."""
    return 18 * c3 * c2 * c1 * c0 - 4 * c2**3 * c0 + c2**2 * c1**2 - 4 * c3 * c1**3 - 27 * c3**2 * c0**2


def _mp(q):
    return mp.mpf(q.numerator) / q.denominator


def exact_solutions(m, rho_sq):
    """The real roots of (9) at the joint point ``rho_sq`` (floats, read exactly), and g^2 at each.

    Returns
    -------
    dict
        ``sign``: the sign of the discriminant of (9) (+1: three distinct real roots, -1: one);
        ``g2``: g^2 at each real root (floats of 60-digit values); ``count``: the number of real
        solutions, two per real root with g^2 > 0; ``pair_g2``: where the sign is -1, g^2 at the
        real part of the complex pair (the double root the pair becomes on C), else None.
    """
    b, d, h = Fraction(m.b), Fraction(m.d), Fraction(m.h)
    r1, r2, r3 = (Fraction(float(v)) for v in rho_sq)
    d2, d3 = (r2 - r1) / 4, (r3 - r1) / 4
    p3, p2, p1, p0 = paper_cubic(b, d, h, d2, d3)
    disc = cubic_discriminant(p3, p2, p1, p0)
    if disc == 0:
        raise ValueError("the joint point is exactly on C")
    with mp.workdps(DIGITS):
        B, D, H, D2, D3, R1 = (_mp(v) for v in (b, d, h, d2, d3, r1))
        coeffs = [_mp(p) for p in (p3, p2, p1, p0)]
        if p3 == 0:  # a root at psi = pi/2, the others of the quadratic
            roots = [None] + list(mp.polyroots(coeffs[1:], maxsteps=400, extraprec=400))
        else:
            roots = list(mp.polyroots(coeffs, maxsteps=400, extraprec=400))
        roots.sort(key=lambda z: 0 if z is None else abs(mp.im(z)))
        nreal = 3 if disc > 0 else 1

        def g2(t):
            if t is None:
                a2, a3 = mp.mpf(0), H
            else:
                c = 1 / mp.sqrt(1 + t * t)
                a2, a3 = B * c, D * c + H * t * c
            # (7) or (8), whichever has the larger a_i
            r = (a2 * a2 - D2) / (2 * a2) if abs(a2) >= abs(a3) else (a3 * a3 - D3) / (2 * a3)
            return R1 / 4 - r * r

        gs = [g2(None if z is None else mp.re(z)) for z in roots[:nreal]]
        pair = None if nreal == 3 else float(g2(mp.re(roots[1])))
    return {
        "sign": 1 if disc > 0 else -1,
        "g2": [float(g) for g in gs],
        "count": 2 * sum(1 for g in gs if g > 0),
        "pair_g2": pair,
    }


def distance_to_c(m, point, n=2048, zooms=8):
    """Euclidean distance from ``point`` (2,) of the (delta2, delta3) plane to C, to rounding.

    C sampled at ``n`` angles over a turn of pi and at angles log-spaced down to 1e-15 on both
    sides of each cusp (two arcs are tangent there), the four best local minima refined by
    ``zooms`` rounds of 101 samples between their neighbours.
    """
    point = np.asarray(point, dtype=float)
    cusps = cusp_angles(m)
    off = np.logspace(-15, -0.5, 200)
    psi = np.sort(
        np.concatenate(
            [cusps[0] + np.linspace(0.0, np.pi, n)] + [c + side * off for c in cusps for side in (-1.0, 1.0)]
        )
    )
    psi = np.concatenate([psi[-1:] - np.pi, psi, psi[:1] + np.pi])

    def dist(x):
        return np.hypot(*(m.deltas(x, critical_r(m, x)) - point).T)

    dd = dist(psi)
    local = np.flatnonzero((dd[1:-1] <= dd[:-2]) & (dd[1:-1] <= dd[2:])) + 1
    best = float(dd.min())
    for i in local[np.argsort(dd[local])[:4]]:
        lo, hi = psi[i - 1], psi[i + 1]
        for _ in range(zooms):
            x = np.linspace(lo, hi, 101)
            v = dist(x)
            j = int(np.argmin(v))
            best = min(best, float(v[j]))
            lo, hi = x[max(j - 1, 0)], x[min(j + 1, 100)]
    return best


def exactly_inside_deltoid(m, delta):
    """Whether points (..., 2) of the (delta2, delta3) plane are strictly inside C, decided exactly:
    the discriminant of the cubic (9) in rational arithmetic on the floats as given (independent of
    the package's floating-point `inside_deltoid`, whose sign is rounding next to C)."""
    b, d, h = (Fraction(float(v)) for v in (m.b, m.d, m.h))
    flags = []
    for d2, d3 in np.reshape(delta, (-1, 2)):
        d2, d3 = Fraction(float(d2)), Fraction(float(d3))
        disc = cubic_discriminant(*paper_cubic(b, d, h, d2, d3))
        flags.append(disc > 0)
    return np.reshape(flags, np.shape(delta)[:-1])
