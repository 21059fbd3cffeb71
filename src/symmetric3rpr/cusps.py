r"""Cusps (Sections III-A and IV).

The curve :math:`C` has three cusps, at the angles of equation (14),
:math:`\tan 3\psi = (d^2 - bd - h^2)/((b - 2d)h)`. Over each, the critical
surface :math:`\Sigma_1` carries a line of cusps :math:`(\psi_\mathrm{cusp},
r_\mathrm{cusp}, g)`, whose image in the joint space is a half-line parallel to
:math:`(1, 1, 1)` starting at :math:`g = 0`, where
:math:`\rho_1^2 = 4 r_\mathrm{cusp}^2`: these are the bifurcation values.
"""

from __future__ import annotations

import numpy as np

from ._validation import GEOMETRY_MAX, GEOMETRY_MIN, finite_array, finite_scalar, takes_manipulator
from .coordinates import g_squared_from_rho1_sq, rho1_sq_from_nu
from .singularities import critical_r_of, cusp_angles, cusp_angles_of, cusp_points, cusp_radii

__all__ = [
    "cusp_angles",
    "cusp_radii",
    "cusp_points",
    "bifurcation_values",
    "bifurcation_values_grid",
    "cusp_count",
    "slice_cusps",
    "section_cusps",
]

# cusp_angles, cusp_radii and cusp_points (equation (14), the cusps of C) live in
# symmetric3rpr.singularities with the curve C; they are re-exported here.


def _bifurcation_values_of(b, d, h):
    r""":math:`4 r_\mathrm{cusp}^2` sorted, for arrays of geometries (equations (11), (14)); shape (..., 3)."""
    b, d, h = (np.asarray(v, dtype=float)[..., None] for v in (b, d, h))
    radii = critical_r_of(b, d, h, cusp_angles_of(b[..., 0], d[..., 0], h[..., 0]))
    return np.sort(4.0 * radii * radii, axis=-1)


@takes_manipulator
def bifurcation_values(m):
    r"""The bifurcation values :math:`\beta_1 \le \beta_2 \le \beta_3` (Section IV).

    They are the :math:`\rho_1^2 = 4 r_\mathrm{cusp}^2` of the origins of the
    three half-lines of cusps.

    Returns
    -------
    ndarray, shape (3,)

    Examples
    --------
    The paper's example (Section IV): :math:`\beta = 1/8, 1/8, 2`.

    >>> from symmetric3rpr import Manipulator
    >>> from symmetric3rpr.cusps import bifurcation_values
    >>> print(bifurcation_values(Manipulator(1, 0, 1)).round(6))
    [0.125 0.125 2.   ]
    """
    return _bifurcation_values_of(m.b, m.d, m.h)


def bifurcation_values_grid(b, d, h):
    r"""The bifurcation values for arrays of geometries (the paper's Figure 7), shape (..., 3).

    The formulas of equations (11) and (14) used by :func:`bifurcation_values`
    broadcast over arrays of :math:`(b, d, h)`; this evaluates them on a whole
    grid at once.

    Parameters
    ----------
    b, d, h : array_like
        Geometries, broadcast together, in the range of :class:`~symmetric3rpr.kinematics.Manipulator`
        (:math:`10^{-6} \le b, |h| \le 10^6`, :math:`|d| \le 10^6`).
    """
    b, d, h = np.broadcast_arrays(
        *(finite_array(k, v, GEOMETRY_MAX) for k, v in (("b", b), ("d", d), ("h", h)))
    )
    if np.any(b < GEOMETRY_MIN):
        raise ValueError(f"b must be positive (the length A1A2), at least {GEOMETRY_MIN:g}")
    if np.any(np.abs(h) < GEOMETRY_MIN):
        raise ValueError(
            f"h must be nonzero (h = 0 makes the base triangle flat), |h| at least {GEOMETRY_MIN:g}"
        )
    return _bifurcation_values_of(b, d, h)


def _nonnegative_level(c):
    c = finite_array("rho1_sq", c)
    if np.any(c < 0):
        raise ValueError("rho1_sq must be nonnegative: a slice rho1^2 = c < 0 is outside the joint space")
    return c


@takes_manipulator
def cusp_count(m, rho1_sq):
    r"""Number of cusp points in the slice :math:`\rho_1^2 = c` of the joint space.

    0 for :math:`c < \beta_1`, 1 for :math:`\beta_1 < c < \beta_2`, 2 for
    :math:`\beta_2 < c < \beta_3`, 3 for :math:`c > \beta_3` (Section IV); at
    :math:`c = \beta_i` the cusp is the origin of its half-line and is not counted.

    Parameters
    ----------
    m : Manipulator
    rho1_sq : array_like
        :math:`c \ge 0`.

    Returns
    -------
    int or ndarray of int

    Examples
    --------
    The paper's example, :math:`\beta = 1/8, 1/8, 2`:

    >>> from symmetric3rpr import Manipulator
    >>> from symmetric3rpr.cusps import cusp_count
    >>> print(cusp_count(Manipulator(1, 0, 1), [0.1, 1.0, 4.0]))
    [0 2 3]
    """
    c = _nonnegative_level(rho1_sq)
    count = np.sum(bifurcation_values(m) < c[..., None], axis=-1)
    return int(count) if count.ndim == 0 else count


@takes_manipulator
def slice_cusps(m, rho1_sq):
    r"""The cusps of the slice :math:`\rho_1^2 = c`: joint points, array (k, 3), :math:`k` = :func:`cusp_count`.

    The line of cusps over cusp :math:`i` is :math:`(\psi_i, r_i, g)` (equations (11), (14));
    it meets the slice where :math:`g^2 = c/4 - r_i^2` (equation (4)), a cusp of the
    slice when :math:`g^2 > 0` (at :math:`g = 0`, :math:`c = \beta`, it is the origin of
    the half-line). The points are the leg lengths (4)-(6) there, with :math:`g > 0`,
    in the order of the cusp angles.

    Parameters
    ----------
    m : Manipulator
    rho1_sq : float
        The level :math:`c \ge 0` of one slice (a single number, not an array).

    Returns
    -------
    ndarray, shape (k, 3)
        :math:`(\rho_1^2, \rho_2^2, \rho_3^2)` of each cusp point, :math:`\rho_1^2 = c`.
    """
    c = float(_nonnegative_level(finite_scalar("rho1_sq", rho1_sq)))
    psi, r = cusp_angles(m), cusp_radii(m)
    g2 = g_squared_from_rho1_sq(c, r)
    keep = g2 > 0
    return m.leg_lengths_squared(psi[keep], r[keep], np.sqrt(g2[keep])).reshape(-1, 3)


@takes_manipulator
def section_cusps(m, nu):
    r"""Which of the three cusps of :math:`C` lie in the section :math:`\nu = k` of the joint space.

    Cusp :math:`i` of :math:`C` is the point :math:`\delta` of the half-line of cusps
    (Section IV) at the level :math:`\nu` when :math:`g^2 = \rho_1^2/4 - r_i^2 \ge 0`,
    with :math:`\rho_1^2 = (\nu - 4(\delta_2 + \delta_3))/3` (Section V).

    Parameters
    ----------
    m : Manipulator
    nu : array_like
        Levels :math:`k`.

    Returns
    -------
    ndarray of bool, shape (..., 3)
        In the order of the cusp angles (:func:`cusp_points`).
    """
    nu = finite_array("nu", nu)
    rho1_sq = rho1_sq_from_nu(nu[..., None], cusp_points(m))
    return g_squared_from_rho1_sq(rho1_sq, cusp_radii(m)) >= 0
