r"""The first singular surface: the jacobian curve :math:`\Gamma` and the curve :math:`C` (Section III-A).

:math:`\Phi: (\psi, r) \mapsto (\delta_2, \delta_3)` is the map of equations
(7)-(8). Its jacobian curve :math:`\Gamma` is the graph
:math:`r = r_\Gamma(\psi)` of equation (11); its image :math:`C = \Phi(\Gamma)`
is the deltoid, base of the cylinder :math:`S_1` (generatrix :math:`(1,1,1)`).
The critical surface :math:`\Sigma_1` is :math:`\Gamma \times \mathbb{R}_g`.

Here also: the three cusps of :math:`C` (equation (14)), its arcs, centre, normals
and the circle through its cusps, and the test "is this pose singular"
(:math:`\det J = 0` on :math:`\Sigma_1 \cup \Sigma_2`) with one tolerance,
:data:`SINGULAR_TOL`.
"""

from __future__ import annotations

import numpy as np

from ._validation import count, finite_array, finite_scalar, flag, last_axis, takes_manipulator, tolerance
from .coordinates import wrap_psi

SINGULAR_TOL = 1e-7
r"""A pose is singular when :math:`|g|` or :math:`|r - r_\Gamma(\psi)|` is below this times the
manipulator's size :math:`\max(b, |d|, |h|)` (:func:`singular_tolerance`).

Solutions of the direct kinematics at a singular joint point are double roots of the
cubic (9), computed to about :math:`\sqrt{\varepsilon} \approx 1.5\cdot 10^{-8}`
(:math:`\varepsilon` the machine epsilon) relative to the lengths of the problem: a tolerance
below that would call them regular. Relative, so that a change of unit (the manipulator
:math:`(kb, kd, kh)` and its poses :math:`(\psi, kr, kg)`) changes no verdict.
"""

__all__ = [
    "SINGULAR_TOL",
    "critical_r",
    "critical_r_of",
    "cusp_angles",
    "cusp_angles_of",
    "cusp_radii",
    "cusp_points",
    "arc_label",
    "deltoid_center",
    "deltoid_normals",
    "deltoid_circle",
    "jacobian_determinant",
    "aspect",
    "singular_on",
    "singular_tolerance",
    "deltoid",
    "deltoid_rational",
    "jacobian_phi",
    "cubic_discriminant",
    "is_hypocycloid",
    "singularity_distances",
    "cusp_cubic_coefficients",
    "curve_c_residuals",
    "curvature_sign_changes",
]


@takes_manipulator
def critical_r(m, psi):
    r"""The jacobian curve :math:`\Gamma` of :math:`\Phi`, equation (11).

    .. math::
        r = \frac{\cos\psi}{h}\Big((h^2 + bd - d^2)\cos\psi\sin\psi
            + (2d - b)h\cos^2\psi + (b - d)h\Big)

    Parameters
    ----------
    m : Manipulator
    psi : array_like
        Angles :math:`\psi`, any shape and any turn.

    Returns
    -------
    ndarray
        :math:`r_\Gamma(\psi)`, same shape as ``psi``; :math:`r_\Gamma(\psi+\pi) = -r_\Gamma(\psi)`.
    """
    return critical_r_of(m.b, m.d, m.h, finite_array("psi", psi))


def critical_r_unchecked(m, psi):
    r""":func:`critical_r` without the checks, for a float array ``psi`` made by the caller.

    For the inner loops (:mod:`symmetric3rpr.segments`, :mod:`symmetric3rpr.strokes`), where the
    checks cost more than the arithmetic: the same floats as :func:`critical_r`, operation for
    operation (equation (11); tests/test_singularities.py compares them).
    """
    b, d, h = m.b, m.d, m.h
    c, s = np.cos(psi), np.sin(psi)
    return c / h * ((h * h + b * d - d * d) * c * s + (2 * d - b) * h * c * c + (b - d) * h)


def critical_r_of(b, d, h, psi):
    r"""Equation (11) for arrays of geometries :math:`(b, d, h)` and angles, broadcast together.

    Figure 7 (:func:`symmetric3rpr.cusps.bifurcation_values_grid`) evaluates it over a grid of
    geometries. ValueError if an input is not finite or if ``h`` vanishes.
    """
    b, d, h, psi = _geometry_arrays(b, d, h, psi)
    c, s = np.cos(psi), np.sin(psi)
    return c / h * ((h * h + b * d - d * d) * c * s + (2 * d - b) * h * c * c + (b - d) * h)


def _geometry_arrays(b, d, h, *more):
    """Finite float arrays ``b, d, h`` (and ``psi``), broadcast, with ``h`` nonzero."""
    names = ("b", "d", "h", "psi")
    arrays = np.broadcast_arrays(*(finite_array(k, v) for k, v in zip(names, (b, d, h, *more), strict=False)))
    if np.any(arrays[2] == 0):
        raise ValueError("h must be nonzero: h = 0 makes the base triangle flat")
    return arrays


@takes_manipulator
def cusp_angles(m):
    r"""The three cusp angles :math:`\psi_\mathrm{cusp}`, equation (14).

    :math:`\psi_\mathrm{cusp} = \tfrac13 \arctan\frac{d^2 - bd - h^2}{(b - 2d)h} + k\frac{\pi}{3}
    \pmod{\pi}`, :math:`k = 0, 1, 2` (Section IV).

    Returns
    -------
    ndarray, shape (3,)
        Ascending, in :math:`[-\pi/2, \pi/2)`.

    Examples
    --------
    The paper's example (Section III-C): :math:`-5\pi/12, -\pi/12, \pi/4`.

    >>> import numpy as np
    >>> from symmetric3rpr import Manipulator
    >>> from symmetric3rpr.singularities import cusp_angles
    >>> print((cusp_angles(Manipulator(1, 0, 1)) * 12 / np.pi).round(6))
    [-5. -1.  3.]
    """
    return cusp_angles_of(m.b, m.d, m.h)


def cusp_angles_of(b, d, h):
    r"""Equation (14) for arrays of geometries: shape (..., 3), ascending in :math:`[-\pi/2, \pi/2)`.

    ValueError if an input is not finite or if ``h`` vanishes.
    """
    b, d, h = _geometry_arrays(b, d, h)
    base = np.arctan2(d * d - b * d - h * h, (b - 2 * d) * h) / 3.0
    return np.sort(wrap_psi(base[..., None] + np.arange(3) * np.pi / 3.0), axis=-1)


@takes_manipulator
def cusp_radii(m):
    r""":math:`r_\mathrm{cusp} = r_\Gamma(\psi_\mathrm{cusp})` (equation (11)) for the three cusp angles."""
    return critical_r(m, cusp_angles(m))


@takes_manipulator
def cusp_points(m):
    r"""The three cusps of :math:`C` in the :math:`(\delta_2, \delta_3)` plane, array (3, 2).

    The points of the parameterisation (12) at the cusp angles of equation (14).
    """
    return m.deltas(cusp_angles(m), cusp_radii(m))


@takes_manipulator
def arc_label(m, psi):
    r"""The arc of :math:`C` (1, 2 or 3) containing :math:`\Phi(\psi, r_\Gamma(\psi))`.

    Cusps :math:`k = 1, 2, 3` by increasing :math:`\psi_\mathrm{cusp} \in [-\pi/2, \pi/2)`
    (equation (14)); arc :math:`k` is the image of :math:`\Gamma` for :math:`\psi`
    in :math:`[\psi_k, \psi_{k+1})` modulo :math:`\pi`, with
    :math:`\psi_4 = \psi_1 + \pi`. A cusp belongs to the arc that starts there
    (the convention of Section V, :mod:`symmetric3rpr.assembly_modes`).

    Parameters
    ----------
    m : Manipulator
    psi : array_like
        Any angle; only :math:`\psi \bmod \pi` matters (:math:`\Gamma` is the same
        set of glide reflections at :math:`\psi` and :math:`\psi + \pi`).

    Returns
    -------
    int or ndarray of int
    """
    psi = finite_array("psi", psi)
    cusps = cusp_angles(m)
    u = np.mod(psi - cusps[0], np.pi)
    u = np.where(u >= np.pi, 0.0, u)
    label = 1 + np.searchsorted(cusps[1:] - cusps[0], u, side="right")
    return int(label) if label.ndim == 0 else label


@takes_manipulator
def deltoid_center(m):
    r"""The centre of :math:`C`: the centroid of its three cusps.

    Used by the planner of Section V to route about C.

    :math:`C` is an affine image of a deltoid, so it is star-shaped about
    this point (every ray from it meets :math:`C` once).
    """
    return cusp_points(m).mean(axis=0)


@takes_manipulator
def deltoid_normals(m, psi):
    r"""Unit normals of :math:`C` at the points :math:`\Phi(\psi, r_\Gamma(\psi))`, pointing out of :math:`C`.

    :math:`\Phi(\psi, r) = (a_2^2, a_3^2) - 2r(a_2, a_3)` with :math:`a_2 = b\cos\psi`,
    :math:`a_3 = d\cos\psi + h\sin\psi` (equations (7)-(8)); :math:`C` is the envelope
    of the lines :math:`r \mapsto \Phi(\psi, r)`, so its tangent at the point of
    parameter :math:`\psi` is :math:`(a_2, a_3)` and :math:`(-a_3, a_2)` is normal. That
    normal field is smooth, but the outward normal changes side at each cusp (both arcs
    leave a cusp along the same tangent) and with :math:`\psi \mapsto \psi + \pi`
    (:math:`(a_2, a_3)` changes sign): the sign is :math:`(-1)^{k + j}` for arc
    :math:`k` (:func:`arc_label`) in the :math:`j`-th turn of length :math:`\pi`, times the
    sign that makes the normal at the middle of arc 1 point away from
    :func:`deltoid_center`. At a cusp the normal is that of the arc starting there.

    Parameters
    ----------
    m : Manipulator
    psi : array_like, shape (...)
        Parameters of the points of :math:`\Gamma` (any turn).

    Returns
    -------
    ndarray, shape (..., 2)
        :math:`(n_2, n_3)` in the :math:`(\delta_2, \delta_3)` plane.
    """
    psi = finite_array("psi", psi)
    cusps = cusp_angles(m)

    def field(angle):
        a2, a3 = m.axis_offsets(angle)
        n = np.stack([-a3, a2], axis=-1)
        return n / np.linalg.norm(n, axis=-1, keepdims=True)

    mid = 0.5 * (cusps[0] + cusps[1])
    p_mid = m.deltas(mid, critical_r(m, mid))
    sigma = np.sign(np.dot(p_mid - deltoid_center(m), field(mid)))
    turn = np.floor((psi - cusps[0]) / np.pi)
    parity = np.where(np.mod(turn + arc_label(m, psi) - 1, 2) == 0, 1.0, -1.0)
    return (sigma * parity)[..., None] * field(psi)


@takes_manipulator
def deltoid_circle(m, rtol=1e-12):
    r"""The circle through the three cusps of :math:`C`: centre (2,) and radius.

    For the hypocycloid (:func:`is_hypocycloid`, e.g. the paper's :math:`b = h = 1, d = 0`)
    :math:`C` is inscribed in it (Section III-C: centre :math:`(1/4, 1/4)`, radius
    :math:`\sqrt{9/8}`); for other geometries it is only the circumcircle of the cusps.

    Raises
    ------
    ValueError
        If the three cusps are collinear (to ``rtol`` of the size of their triangle):
        no circle passes through them. :math:`C` is an affine image of a deltoid, so
        this only happens when that affine map degenerates.
    """
    rtol = tolerance("rtol", rtol)
    (ax, ay), (bx, by), (cx, cy) = cusp_points(m)
    dd = 2.0 * (ax * (by - cy) + bx * (cy - ay) + cx * (ay - by))
    size = max(abs(v) for v in (ax - cx, ay - cy, bx - cx, by - cy))
    if abs(dd) <= rtol * size * size:
        raise ValueError(f"the cusps of C for {m!r} are collinear: no circle passes through them")
    sa, sb, sc = ax * ax + ay * ay, bx * bx + by * by, cx * cx + cy * cy
    centre = np.array(
        [
            (sa * (by - cy) + sb * (cy - ay) + sc * (ay - by)) / dd,
            (sa * (cx - bx) + sb * (ax - cx) + sc * (bx - ax)) / dd,
        ]
    )
    return centre, float(np.hypot(ax - centre[0], ay - centre[1]))


@takes_manipulator
def jacobian_determinant(m, psi, r, g):
    r"""Jacobian determinant :math:`\det \partial(\rho_1^2, \rho_2^2, \rho_3^2)/\partial(\psi, r, g)`.

    From equations (4)-(6) it factors as
    :math:`512\, b h\, g\, (r_\Gamma(\psi) - r)`, with :math:`r_\Gamma` the
    jacobian curve (11): it vanishes on :math:`\Sigma_2` (:math:`g = 0`)
    and on :math:`\Sigma_1` (:math:`r = r_\Gamma(\psi)`).
    """
    psi, r, g = np.broadcast_arrays(finite_array("psi", psi), finite_array("r", r), finite_array("g", g))
    return 512.0 * m.b * m.h * g * (critical_r(m, psi) - r)


@takes_manipulator
def aspect(m, psi, r, g):
    r"""Aspect of a pose: the sign, +1 or -1, of :func:`jacobian_determinant`.

    Section III: :math:`\det J = 512\,bh\,g\,(r_\Gamma(\psi) - r)`, with :math:`r_\Gamma` of equation (11).

    The two aspects are the two regions of the workspace separated by
    :math:`\Sigma_1` and :math:`\Sigma_2`. The sign is unchanged by the
    identification :math:`(\psi, r, g) = (\psi + \pi, -r, -g)`.

    Raises
    ------
    ValueError
        If a pose is singular (on :math:`\Sigma_1` or :math:`\Sigma_2`).
    """
    psi, r, g = np.broadcast_arrays(finite_array("psi", psi), finite_array("r", r), finite_array("g", g))
    # The sign of 512 b h g (r_Gamma - r) as a product of signs: no overflow, no NaN.
    sign = (np.sign(m.b * m.h) * np.sign(g) * np.sign(critical_r(m, psi) - r)).astype(int)
    if np.any(sign == 0):
        raise ValueError(
            "pose is singular (det J = 0: g = 0 on Sigma_2, or r = critical_r(psi) "
            "on Sigma_1); it belongs to no aspect"
        )
    return sign if sign.ndim else int(sign)


@takes_manipulator
def singular_tolerance(m):
    r"""The distance to :math:`\Sigma_1` or :math:`\Sigma_2` below which a pose of ``m`` is singular.

    :data:`SINGULAR_TOL` times the manipulator's size :math:`\max(b, |d|, |h|)` (the tolerance
    scales with the manipulator: that of :math:`(kb, kd, kh)` is :math:`k` times that of
    :math:`(b, d, h)`); :data:`SINGULAR_TOL` itself for the paper's example.

    Parameters
    ----------
    m : Manipulator

    Returns
    -------
    float
    """
    return SINGULAR_TOL * m.size


@takes_manipulator
def singular_on(m, pose, tol=SINGULAR_TOL):
    r"""Which critical surface a pose lies on: ``None``, ``"Sigma1"`` or ``"Sigma2"``.

    :math:`\Sigma_2` is :math:`g = 0`, :math:`\Sigma_1` is :math:`r = r_\Gamma(\psi)`
    (equation (11)); a pose is on one when its distance (:func:`singularity_distances`)
    is below ``tol`` times the manipulator's size :math:`\max(b, |d|, |h|)` (with the default,
    :func:`singular_tolerance`). A pose on both is reported on ``"Sigma2"``.

    Parameters
    ----------
    m : Manipulator
    pose : array_like, shape (3,)
    tol : float
        Nonnegative, relative to :math:`\max(b, |d|, |h|)` (so that the verdict does not change
        with the unit of length).

    Returns
    -------
    None or str
    """
    pose = last_axis("pose", pose, 3)
    if pose.shape != (3,):
        raise ValueError(f"pose must be one pose (psi, r, g), shape (3,), got shape {pose.shape}")
    tol = finite_scalar("tol", tol)
    if tol < 0:
        raise ValueError(f"tol must be nonnegative, got {tol!r}")
    gap_g, gap_r = singularity_distances(m, pose)
    tol = tol * m.size
    if gap_g < tol:
        return "Sigma2"
    if gap_r < tol:
        return "Sigma1"
    return None


@takes_manipulator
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

    Raises
    ------
    ValueError
        If a coefficient is not finite or exceeds 1e75 in absolute value (the terms are
        products of four coefficients, and must stay finite).
    """
    with_scale = flag("with_scale", with_scale)
    a3, a2, a1, a0 = (finite_array(k, v, 1e75) for k, v in (("a3", a3), ("a2", a2), ("a1", a1), ("a0", a0)))
    return cubic_discriminant_unchecked(a3, a2, a1, a0, bool(with_scale))


def cubic_discriminant_unchecked(a3, a2, a1, a0, with_scale=False):
    """:func:`cubic_discriminant` without the input checks, for inner loops.

    Parameters
    ----------
    a3, a2, a1, a0 : ndarray or float
        Finite coefficients, broadcast together, not checked.
    with_scale : bool
        Also return the sum of the absolute values of the five terms.

    Returns
    -------
    ndarray, or (ndarray, ndarray) with ``with_scale``
    """
    terms = (
        18 * a3 * a2 * a1 * a0,
        -4 * a2**3 * a0,
        a2 * a2 * a1 * a1,
        -4 * a3 * a1**3,
        -27 * a3 * a3 * a0 * a0,
    )
    disc = sum(terms)
    if with_scale:
        return disc, sum(np.abs(term) for term in terms)
    return disc


@takes_manipulator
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
    n = count("n", n, 4)
    psi0 = cusp_angles(m)[0]
    psi = psi0 + np.linspace(0.0, np.pi, int(n))
    return m.deltas(psi, critical_r(m, psi))


@takes_manipulator
def deltoid_rational(m, t):
    r"""The rational parameterisation (12) of :math:`C` by :math:`t = \tan\psi`.

    Returns
    -------
    ndarray, shape (..., 2)
    """
    t = finite_array("t", t, 1e50)  # (1 + t^2)^2 h and (h t + d)^2 (h t^2 ...) must stay finite
    b, d, h = m.b, m.d, m.h
    den = (1 + t * t) ** 2 * h
    d2 = b * ((2 * d - b) * h * t * t + (2 * d * d - 2 * b * d - 2 * h * h) * t + (b - 2 * d) * h)
    d3 = (h * t + d) ** 2 * (h * t * t + 2 * (d - b) * t - h)
    return np.stack([d2 / den, d3 / den], axis=-1)


@takes_manipulator
def is_hypocycloid(m, tol=1e-9):
    r"""Whether the curve :math:`C` of ``m`` is a hypocycloid with three cusps.

    Along :math:`\Gamma` (equations (7)-(8) and (11)), with :math:`T = 2\psi`,
    :math:`\delta_2 + i\delta_3 = c_0 + Pe^{iT} + Qe^{-iT} + Re^{2iT} + Se^{-2iT}`
    is always an affine image of the deltoid :math:`2e^{iT} + e^{-2iT}`; the
    image is a hypocycloid exactly when the affine map is a similarity, i.e.
    :math:`PQ = 0`. :math:`P` carries the factor :math:`b - h + id` and
    :math:`Q` the factor :math:`b + h + id`, so :math:`C` is a hypocycloid
    exactly when :math:`d = 0` and :math:`|h| = b`, as in the paper's example
    :math:`b = h = 1, d = 0` (Section III-C); it is then inscribed in the circle
    through its three cusps. The proof, for every :math:`b > 0, h \ne 0`, is the
    claim ``hypocycloid_condition`` of :mod:`symmetric3rpr.symbolic` (book,
    Section III, "When is C a hypocycloid?").

    Parameters
    ----------
    m : Manipulator
    tol : float
        Relative tolerance on :math:`d = 0` and :math:`|h| = b`, relative to
        :math:`\max(b, |d|, |h|)`.

    Returns
    -------
    bool

    Examples
    --------
    >>> from symmetric3rpr import Manipulator
    >>> from symmetric3rpr.singularities import is_hypocycloid
    >>> is_hypocycloid(Manipulator(1, 0, 1)), is_hypocycloid(Manipulator(1, 0.2, 1))
    (True, False)
    """
    tol = tolerance("tol", tol)
    scale = max(m.b, abs(m.h), abs(m.d))
    return abs(m.d) <= tol * scale and abs(abs(m.h) - m.b) <= tol * scale


@takes_manipulator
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
    poses = last_axis("poses", poses, 3)
    psi, r, g = poses[..., 0], poses[..., 1], poses[..., 2]
    return np.stack([np.abs(g), np.abs(r - critical_r(m, psi))], axis=-1)


@takes_manipulator
def cusp_cubic_coefficients(m):
    r"""The coefficients of the cubic (13), whose roots are the parameters :math:`t = \tan\psi` of the cusps.

    .. math::
        (b - 2d)h\,t^3 + 3(h^2 - d^2 + db)\,t^2 + 3h(2d - b)\,t + d^2 - db - h^2 = 0

    The stationary points of the parameterisation (12) (derived by sympy in
    :func:`symmetric3rpr.symbolic.derivations.stationary_cubic`, claim ``cusps_cubic``).

    Returns
    -------
    ndarray, shape (4,)
        Highest degree first; the leading one vanishes when :math:`b = 2d` (a cusp at
        :math:`\psi = \pm\pi/2`).
    """
    b, d, h = m.b, m.d, m.h
    return np.array(
        [(b - 2 * d) * h, 3 * (h * h - d * d + d * b), 3 * h * (2 * d - b), d * d - d * b - h * h]
    )


@takes_manipulator
def curve_c_residuals(m, psi):
    r"""How well the descriptions of :math:`C` in Section III-A agree for one geometry: the largest errors.

    At the angles ``psi`` (points :math:`\Phi(\psi, r_\Gamma(\psi))` of :math:`C`, equations (7)-(8)
    and (11)) and at the real roots :math:`t` of (13):

    * ``"disc_on_C"``: the discriminant of the cubic (9) (:func:`cubic_discriminant`) on :math:`C`,
      over :math:`(|a_3| + |a_2| + |a_1| + |a_0|)^4` (it is homogeneous of degree 4 in the coefficients);
    * ``"rational"``: the parameterisation (12) (:func:`deltoid_rational`) against :math:`\Phi(\Gamma)`,
      relative to the size of :math:`C` (the largest :math:`|\delta_i|` on it);
    * ``"velocity"``: the velocity of (12) at the roots of (13) (central differences, step
      :math:`h_t = 10^{-6}(1 + |t|)`: a rounding error of order :math:`\varepsilon/h_t \approx 2\cdot 10^{-10}`),
      relative to the size of :math:`C`;
    * ``"tan3psi"``: the roots of (13) in (14), as
      :math:`|\sin 3\psi\,(b - 2d)h - \cos 3\psi\,(d^2 - bd - h^2)|` over :math:`|(b - 2d)h| + |d^2 - bd - h^2|`;
    * ``"disc13"``: the discriminant of (13) against :math:`108(d^2 + h^2)^2((d - b)^2 + h^2)^2`, relative.

    Each is 0 in exact arithmetic; computed, a few units of rounding (``tests/test_singularities.py``
    checks both that and that a wrong (12) or (13) shows).

    Parameters
    ----------
    m : Manipulator
    psi : array_like
        Angles, at least one.

    Returns
    -------
    dict of str to float
    """
    psi = finite_array("psi", psi).ravel()
    if psi.size == 0:
        raise ValueError("psi must hold at least one angle")
    b, d, h = m.b, m.d, m.h
    on_c = m.deltas(psi, critical_r(m, psi))
    cubic = np.moveaxis(m.cubic_coefficients(*on_c.T), -1, 0)
    disc, size = cubic_discriminant_unchecked(*cubic), np.sum(np.abs(cubic), axis=0) ** 4
    coefficients = cusp_cubic_coefficients(m)
    roots = np.roots(coefficients)
    t = roots[np.abs(roots.imag) <= 1e-9 * (1 + np.abs(roots))].real
    step = 1e-6 * (1 + np.abs(t))
    velocity = (deltoid_rational(m, t + step) - deltoid_rational(m, t - step)) / (2 * step[:, None])
    extent = np.max(np.abs(deltoid(m, 301)))
    angle, a, c = 3 * np.arctan(t), (b - 2 * d) * h, d * d - b * d - h * h
    closed = 108 * (d * d + h * h) ** 2 * ((d - b) ** 2 + h * h) ** 2
    return {
        "disc_on_C": float(np.max(np.abs(disc) / size)),
        "rational": float(np.max(np.abs(deltoid_rational(m, np.tan(psi)) - on_c)) / extent),
        "velocity": float(np.max(np.abs(velocity)) / extent),
        "tan3psi": float(np.max(np.abs(np.sin(angle) * a - np.cos(angle) * c)) / (abs(a) + abs(c))),
        "disc13": float(abs(cubic_discriminant_unchecked(*coefficients) - closed) / closed),
    }


@takes_manipulator
def curvature_sign_changes(m, n=3001):
    r"""How many times the turning direction of :math:`C` changes along its three arcs (its inflections).

    :math:`C` is sampled by :func:`deltoid` with ``n`` points, from cusp 1 over one period, so the
    cusps are at the samples nearest :math:`k(n - 1)/3`, :math:`k = 0, \ldots, 3` (exactly there when
    ``n - 1`` is a multiple of 3); on each arc, five samples from either cusp are left out, and the
    sign of :math:`\det(p_{k+1} - p_k, p_{k+2} - p_{k+1})` is followed. The claim ``deltoid_shape``
    proves there is no inflection: the count is 0 (book, Section III, step 2 of "When is C a
    hypocycloid?").

    Parameters
    ----------
    m : Manipulator
    n : int
        At least 31.

    Returns
    -------
    int
    """
    n = count("n", n, 31)
    points = deltoid(m, n)
    ends = np.rint(np.arange(4) * (n - 1) / 3).astype(int)
    changes = 0
    for start, stop in zip(ends[:-1], ends[1:], strict=True):  # the three arcs between the cusps
        step = np.diff(points[start + 5 : stop - 4], axis=0)
        turning = step[:-1, 0] * step[1:, 1] - step[:-1, 1] * step[1:, 0]
        changes += int(np.sum(np.diff(np.sign(turning)) != 0))
    return changes
