r"""The first singular surface: the jacobian curve :math:`\Gamma` and the curve :math:`C` (Section III-A).

:math:`\Phi: (\psi, r) \mapsto (\delta_2, \delta_3)` is the map of equations
(7)-(8). Its jacobian curve :math:`\Gamma` is the graph
:math:`r = r_\Gamma(\psi)` of equation (11); its image :math:`C = \Phi(\Gamma)`
is the deltoid, base of the cylinder :math:`S_1` (generatrix :math:`(1,1,1)`).
The critical surface :math:`\Sigma_1` is :math:`\Gamma \times \mathbb{R}_g`.
"""

from __future__ import annotations

import numpy as np

from ._validation import finite_array

__all__ = [
    "critical_r",
    "deltoid",
    "deltoid_rational",
    "jacobian_phi",
    "cubic_discriminant",
    "is_hypocycloid",
    "singularity_distances",
]


def critical_r(m, psi):
    r"""The jacobian curve :math:`\Gamma` of :math:`\Phi`, equation (11).

    .. math::
        r = \frac{\cos\psi}{h}\Big((h^2 + bd - d^2)\cos\psi\sin\psi
            + (2d - b)h\cos^2\psi + (b - d)h\Big)

    Parameters
    ----------
    m : Manipulator
    psi : array_like

    Returns
    -------
    ndarray
        :math:`r_\Gamma(\psi)`, same shape as ``psi``; :math:`r_\Gamma(\psi+\pi) = -r_\Gamma(\psi)`.
    """
    psi = finite_array("psi", psi)
    b, d, h = m.b, m.d, m.h
    c, s = np.cos(psi), np.sin(psi)
    return c / h * ((h * h + b * d - d * d) * c * s + (2 * d - b) * h * c * c + (b - d) * h)


def jacobian_phi(m, psi, r):
    r"""Jacobian determinant of :math:`\Phi` (equations (7)-(8)): :math:`4bh\,(r_\Gamma(\psi) - r)`."""
    psi = finite_array("psi", psi)
    r = finite_array("r", r)
    return 4.0 * m.b * m.h * (critical_r(m, psi) - r)


def cubic_discriminant(a3, a2, a1, a0, *, with_scale=False):
    r"""Discriminant of :math:`a_3 t^3 + a_2 t^2 + a_1 t + a_0`, vectorised.

    :math:`18 a_3 a_2 a_1 a_0 - 4 a_2^3 a_0 + a_2^2 a_1^2 - 4 a_3 a_1^3 - 27 a_3^2 a_0^2`.
    Applied to the cubic (9) it is a quartic in :math:`(\delta_2, \delta_3)` that vanishes
    on :math:`C` (Section III-A) and is positive inside it (three real roots).

    Parameters
    ----------
    a3, a2, a1, a0 : array_like
        Coefficients, highest degree first (as :meth:`Manipulator.cubic_coefficients`).
    with_scale : bool
        Also return the sum of the absolute values of the five terms, the size against
        which a computed discriminant is zero to rounding.

    Returns
    -------
    ndarray, or (ndarray, ndarray) with ``with_scale``
    """
    terms = (18 * a3 * a2 * a1 * a0, -4 * a2**3 * a0, a2 * a2 * a1 * a1, -4 * a3 * a1**3, -27 * a3 * a3 * a0 * a0)
    disc = sum(terms)
    if with_scale:
        return disc, sum(np.abs(term) for term in terms)
    return disc


def deltoid(m, n=301):
    r"""Points of the curve :math:`C = \Phi(\Gamma)` in the :math:`(\delta_2, \delta_3)` plane.

    :math:`C` is traced once as :math:`\psi` runs over an interval of length
    :math:`\pi` (parameterisation (12)). The samples start at the first cusp
    angle and run to the same cusp, so the curve is closed; when ``n - 1`` is a
    multiple of 3 the three cusps are samples (the cusp angles are
    :math:`\pi/3` apart, equation (14)).

    Parameters
    ----------
    m : Manipulator
    n : int
        Number of points, at least 4.

    Returns
    -------
    ndarray, shape (n, 2)
    """
    if not isinstance(n, (int, np.integer)) or n < 4:
        raise ValueError(f"n must be an integer >= 4, got {n!r}")
    psi0 = m.cusp_angles()[0]
    psi = psi0 + np.linspace(0.0, np.pi, int(n))
    return m.deltas(psi, critical_r(m, psi))


def deltoid_rational(m, t):
    r"""The rational parameterisation (12) of :math:`C` by :math:`t = \tan\psi`.

    Returns
    -------
    ndarray, shape (..., 2)
    """
    t = finite_array("t", t)
    b, d, h = m.b, m.d, m.h
    den = (1 + t * t) ** 2 * h
    d2 = b * ((2 * d - b) * h * t * t + (2 * d * d - 2 * b * d - 2 * h * h) * t + (b - 2 * d) * h)
    d3 = (h * t + d) ** 2 * (h * t * t + 2 * (d - b) * t - h)
    return np.stack([d2 / den, d3 / den], axis=-1)


def is_hypocycloid(m, tol=1e-9):
    r"""Whether the curve :math:`C` of ``m`` is a hypocycloid with three cusps.

    Writing :math:`\delta_2 + i\delta_3` on :math:`\Gamma` (equations (7)-(8)
    and (11)) as a trigonometric polynomial in :math:`e^{2i\psi}`, the
    coefficients of :math:`e^{4i\psi}, e^{-2i\psi}` carry the factor
    :math:`b + h + i d` and those of :math:`e^{2i\psi}, e^{-4i\psi}` the factor
    :math:`b - h + i d`. :math:`C` is a hypocycloid (two of the four terms
    vanish) exactly when :math:`d = 0` and :math:`|h| = b`, as in the paper's
    example :math:`b = h = 1, d = 0` (Section III-C); it is then inscribed in
    the circle through its three cusps.
    """
    scale = max(m.b, abs(m.h), abs(m.d))
    return abs(m.d) <= tol * scale and abs(abs(m.h) - m.b) <= tol * scale


def singularity_distances(m, poses):
    r"""Distances of poses to the two critical surfaces, in the workspace coordinates.

    :math:`\Sigma_2` is :math:`g = 0` and :math:`\Sigma_1` is
    :math:`r = r_\Gamma(\psi)` (equation (11)), so the distances along the
    :math:`g` and :math:`r` axes are :math:`|g|` and :math:`|r - r_\Gamma(\psi)|`.

    Returns
    -------
    ndarray, shape (..., 2)
        :math:`(|g|, |r - r_\Gamma(\psi)|)`.
    """
    poses = np.asarray(poses, dtype=float)
    psi, r, g = poses[..., 0], poses[..., 1], poses[..., 2]
    return np.stack([np.abs(g), np.abs(r - m.critical_r(psi))], axis=-1)
