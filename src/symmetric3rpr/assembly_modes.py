r"""Sorting assembly modes: aspects, characteristic curves and labels 0-3 (Section V).

Notation. :math:`\Phi(\psi, r) = (\delta_2, \delta_3)` is the map of equations
(7)-(8), :math:`\Gamma` its jacobian curve :math:`r = r_\Gamma(\psi)` (equation
(11)) and :math:`C = \Phi(\Gamma)` the deltoid. With
:math:`a_2 = b\cos\psi` and :math:`a_3 = d\cos\psi + h\sin\psi`,

.. math::
    \Phi(\psi, r) = (a_2^2, a_3^2) - 2r\,(a_2, a_3),

so for fixed :math:`\psi` the map :math:`r \mapsto \Phi(\psi, r)` runs along a
straight line :math:`L_\psi`. :math:`C` is the envelope of these lines:
:math:`L_\psi` touches :math:`C` at :math:`r = r_\Gamma(\psi)`, is inside
:math:`C` near that point (the arcs of :math:`C` are concave to the exterior)
and crosses :math:`C` again at exactly two points, one on each side. Their
parameters are the two *characteristic curves*
:math:`c_-(\psi) \le r_\Gamma(\psi) \le c_+(\psi)` of Section V, whose cylinders
over the :math:`g` axis are the characteristic surfaces.

Aspects. :math:`\det J = 512\,b h\, g\,(r_\Gamma(\psi) - r)`. Every pose has a
representative with :math:`g > 0` (identification
:math:`(\psi, r, g) = (\psi + \pi, -r, -g)`), and :math:`r_\Gamma(\psi + \pi) = -r_\Gamma(\psi)`.
With :math:`g > 0` and :math:`\psi` over a full turn, the aspect
:math:`\operatorname{sign}(bh)\det J > 0` is :math:`r < r_\Gamma(\psi)` and the
other one is :math:`r > r_\Gamma(\psi)`: they are separated by
:math:`\Sigma_1` and :math:`\Sigma_2`, as the paper says.

Labels. Number the cusps :math:`k = 1, 2, 3` by increasing
:math:`\psi_\mathrm{cusp} \in [-\pi/2, \pi/2)` (equation (14)); arc :math:`k` of
:math:`C` is :math:`\Phi(\psi, r_\Gamma(\psi))` for :math:`\psi` between cusp
:math:`k` and cusp :math:`k + 1` (cusp 4 is cusp 1 shifted by :math:`\pi`).
A pose (taken with :math:`g > 0`) with :math:`r < r_\Gamma(\psi)` moves, as
:math:`r` decreases at fixed :math:`\psi` and :math:`g`, along :math:`L_\psi`
without meeting a singularity; it leaves :math:`C` at
:math:`\Phi(\psi, c_-(\psi))`. So its label is 0 if :math:`r \le c_-(\psi)`
(:math:`\Phi` outside :math:`C`) and otherwise the arc containing
:math:`\Phi(\psi, c_-(\psi))`; symmetrically with :math:`c_+` when
:math:`r > r_\Gamma(\psi)`. A pose on a characteristic surface (on :math:`C` but
off :math:`\Gamma`) gets label 0.

The point :math:`\Phi(\psi, c_\pm(\psi))` of :math:`C` is
:math:`\Phi(\psi', r_\Gamma(\psi'))` with :math:`\psi' = -\psi/2 + \kappa`
(mod :math:`\pi`), where :math:`\kappa` is one of
:math:`\tfrac32\psi_\mathrm{cusp}` and :math:`\tfrac32\psi_\mathrm{cusp} + \pi/2`
(the two ends of the chord of :math:`L_\psi`). This holds because :math:`C` is an
affine image of the standard deltoid, whose tangent at parameter :math:`t`
meets it again at parameters :math:`-t/2` and :math:`-t/2 + \pi`. The tests
check it against the cubic (9) (double root :math:`\tan\psi'` at that point)
and against a dense sampling of :math:`C`.
"""

from __future__ import annotations

from collections import OrderedDict
from fractions import Fraction

import numpy as np

from ._validation import choice, finite_array, finite_scalar, last_axis, level, takes_manipulator
from .coordinates import canonical_pose, g_squared_from_nu, joint_from_nu_delta, nu_delta_from_joint
from .singularities import (
    SINGULAR_TOL,
    arc_label,
    aspect,
    critical_r,
    cubic_discriminant_unchecked,
    cusp_angles,
    cusp_points,
    deltoid_center,
    deltoid_normals,
    singular_on,
    singular_tolerance,
)
from .surfaces import nu_section

__all__ = [
    "length_scale",
    "characteristic_r",
    "characteristic_partners",
    "arc_label",
    "arc_midpoints",
    "deltoid_center",
    "inside_deltoid",
    "deltoid_discriminant",
    "assembly_mode_label",
    "aspect_regions",
    "nu_section_label_positions",
    "psi_r_label_positions",
    "start_with_label",
    "classify_pose",
    "classified_solutions",
    "require_regular",
    "pose_values",
    "characteristic_discriminant",
    "section_label_counts",
    "labels_as_described",
]

# arc_label and deltoid_center (arcs and centre of C) live in symmetric3rpr.singularities
# with the curve C; they are re-exported here.


# ----------------------------------------------------------------- curves
def _chord_half_length(m):
    r""":math:`\sqrt{(h^2 + d^2)(h^2 + d^2 + b^2 - 2bd)}/(4|h|)`, half the chord of :math:`L_\psi` in :math:`r`."""
    b, d, h = m.b, m.d, m.h
    return np.sqrt((h * h + d * d) * (h * h + d * d + b * b - 2 * b * d)) / (4.0 * abs(h))


@takes_manipulator
def characteristic_r(m, psi):
    r"""The two characteristic curves of Section V, :math:`r = c_\pm(\psi)`.

    .. math::
        \begin{aligned}
        c_\pm(\psi) &= \frac{h(2d + b)\cos\psi + (h^2 + bd - d^2)\sin\psi}{4h} \\
            &\qquad \pm \frac{\sqrt{(h^2 + d^2)(h^2 + d^2 + b^2 - 2bd)}}{4|h|}
        \end{aligned}

    (the paper writes :math:`4h` in the second term, assuming :math:`h > 0`).
    They are the points of the :math:`(\psi, r)` plane off :math:`\Gamma` that
    :math:`\Phi` maps onto :math:`C`. :math:`c_\pm(\psi + \pi) = -c_\mp(\psi)`, and
    :math:`c_-(\psi) \le r_\Gamma(\psi) \le c_+(\psi)`, with equality exactly at the
    cusp angles (one of the two at each).

    Parameters
    ----------
    m : Manipulator
    psi : array_like

    Returns
    -------
    ndarray, shape (..., 2)
        ``[..., 0]`` is :math:`c_-` (the lower curve), ``[..., 1]`` is :math:`c_+`.
    """
    psi = finite_array("psi", psi)
    b, d, h = m.b, m.d, m.h
    base = ((2 * d + b) * h * np.cos(psi) + (h * h + b * d - d * d) * np.sin(psi)) / (4.0 * h)
    half = _chord_half_length(m)
    return np.stack([base - half, base + half], axis=-1)


@takes_manipulator
def length_scale(m):
    r"""The length scale of ``m``: the largest of :math:`b`, :math:`|d|`, :math:`|h|` and the half chord.

    The half chord :math:`(c_+ - c_-)/2` of the characteristic curves (:func:`characteristic_r`)
    is the width in :math:`r` of the regions of the labels (large for thin triangles, where
    :math:`r_\Gamma` of equation (11) grows like :math:`1/h`). It is 1 for the paper's example
    and scales with the manipulator (that of :math:`(kb, kd, kh)` is :math:`k` times that of
    :math:`(b, d, h)`). The levels that :func:`symmetric3rpr.cells.slice_cells`,
    :func:`symmetric3rpr.cells.section_cells` and the planner accept are relative to its
    square; the planner's step and margin to it (``planning.plan_scale`` is this scale).

    Parameters
    ----------
    m : Manipulator

    Returns
    -------
    float
    """
    return float(max(m.b, abs(m.d), abs(m.h), _chord_half_length(m)))


@takes_manipulator
def characteristic_partners(m, psi):
    r"""The parameters on :math:`\Gamma` of the points :math:`\Phi(\psi, c_\mp(\psi))` of :math:`C`.

    Returns :math:`\psi'` with :math:`\Phi(\psi', r_\Gamma(\psi')) = \Phi(\psi, c(\psi))`
    for :math:`c = c_-` and :math:`c = c_+` (:func:`characteristic_r`). The cubic
    (9) at that point has the simple root :math:`\tan\psi` and the double root
    :math:`\tan\psi'`. In closed form :math:`\psi' = -\psi/2 + \kappa` with
    :math:`\kappa \in \{\tfrac32\psi_1, \tfrac32\psi_1 + \pi/2\}` (:math:`\psi_1`
    the first cusp angle, equation (14)); the candidate whose image is the
    right point is kept.

    Returns
    -------
    ndarray, shape (..., 2)
        :math:`\psi'` in :math:`[-\pi/2, \pi/2)`, for :math:`c_-` and :math:`c_+`.
    """
    psi = finite_array("psi", psi)
    return _partners(m, psi, characteristic_r(m, psi))


def _partners(m, psi, chars_r):
    """:func:`characteristic_partners` at the float array ``psi`` whose characteristic_r is ``chars_r``."""
    kappa = 1.5 * cusp_angles(m)[0]
    cand = np.stack([-psi / 2 + kappa, -psi / 2 + kappa + np.pi / 2], axis=-1)  # (..., 2)
    img = m.deltas(cand, critical_r(m, cand))  # (..., 2 candidates, 2)
    chars = m.deltas(psi[..., None], chars_r)  # (..., 2 curves, 2)
    # err[..., i, j]: distance from the point of curve i to candidate j.
    err = np.sum((chars[..., :, None, :] - img[..., None, :, :]) ** 2, axis=-1)
    straight = err[..., 0, 0] + err[..., 1, 1] <= err[..., 0, 1] + err[..., 1, 0]
    out = np.where(straight[..., None], cand, cand[..., ::-1])
    return _wrap(out)


def _wrap(psi):
    out = np.mod(psi + np.pi / 2, np.pi) - np.pi / 2
    return np.where(out >= np.pi / 2, out - np.pi, out)


@takes_manipulator
def arc_midpoints(m):
    r"""The middle of each arc: parameters, points of :math:`C` and outward unit normals.

    Section V: the arcs 1, 2, 3 of C that name the labels.

    The middle of arc :math:`k` is at :math:`\psi = (\psi_k + \psi_{k+1})/2`, the
    point farthest (in parameter) from the cusps. The tangent to :math:`C` there
    is the direction :math:`(a_2, a_3)` of the line :math:`L_\psi`
    (:func:`symmetric3rpr.singularities.deltoid_normals`).

    Returns
    -------
    psi : ndarray, shape (3,)
    points : ndarray, shape (3, 2)
    normals : ndarray, shape (3, 2)
        Unit normals pointing out of :math:`C`.
    """
    cusps = np.append(cusp_angles(m), cusp_angles(m)[0] + np.pi)
    psi = 0.5 * (cusps[:-1] + cusps[1:])
    points = m.deltas(psi, critical_r(m, psi))
    return psi, points, deltoid_normals(m, psi)


@takes_manipulator
def inside_deltoid(m, delta):
    r"""Whether points of the :math:`(\delta_2, \delta_3)` plane are strictly inside :math:`C`.

    Inside :math:`C` the cubic (9) has three distinct real roots, outside one:
    the sign of the discriminant of its homogeneous form (which has no root at
    infinity to worry about) decides. The sign is decided exactly for the floats as given:
    the discriminant in floating point where it exceeds a bound of its rounding (that of the
    coefficients of (9), carried through the discriminant's partial derivatives, plus that of
    its five terms), and in rational arithmetic (``fractions.Fraction``) at the other
    points, which lie within rounding of :math:`C`, or next to a cusp, where the discriminant's
    gradient vanishes (there, 1e4 roundings from :math:`C`, the floating-point sign alone can
    be wrong).

    Parameters
    ----------
    m : Manipulator
    delta : array_like, shape (..., 2)
        Points :math:`(\delta_2, \delta_3)`.

    Returns
    -------
    ndarray of bool, shape (...)
        True strictly inside :math:`C`; False outside and on :math:`C`.
    """
    delta = finite_array("delta", delta)
    if delta.ndim == 0 or delta.shape[-1] != 2:
        raise ValueError(f"delta must have shape (2,) or (..., 2), got shape {delta.shape}")
    disc, bound = _discriminant_and_bound(m, delta)
    inside = np.asarray(disc > 0)
    doubt = np.abs(disc) <= bound
    if np.any(doubt):
        inside[doubt] = [_exactly_inside(m, point) for point in delta[doubt]]
    return inside[()] if inside.ndim == 0 else inside


def _discriminant_and_bound(m, delta):
    """The discriminant of (9) at ``delta`` (..., 2) and a bound of its rounding error.

    The coefficients of (9) (:meth:`Manipulator.cubic_coefficients`) are sums of at most four
    products, each rounded: they are within ``8u`` times the sum of the absolute values of their
    terms (``u`` the unit roundoff) of the exact ones. That error moves the discriminant by at
    most its partial derivatives, taken in absolute values at ``|a_i| + e_i`` (a bound over the
    box), times the errors; its own evaluation rounds by at most ``16u`` times the sum of its
    five terms. The bound is twice the total. All are divided by a power of 2 when the
    coefficients are huge (as :func:`deltoid_discriminant` does; exact).
    """
    d2, d3 = np.abs(delta[..., 0]), np.abs(delta[..., 1])
    b, d, h = m.b, abs(m.d), abs(m.h)
    coef = np.moveaxis(m.cubic_coefficients(delta[..., 0], delta[..., 1]), -1, 0)
    sums = np.stack(
        [
            d2 * h,
            d2 * d + b * d3 + b * h * h,
            d2 * h + 2 * b * d * h + b * b * h,
            d2 * d + b * d3 + b * d * d + b * b * d,
        ]
    )
    size = float(np.max(sums, initial=0.0))
    scale = 2.0 ** -np.frexp(size)[1] if size > 1e60 else 1.0
    coef, sums = coef * scale, sums * scale
    disc, terms = cubic_discriminant_unchecked(*coef, with_scale=True)
    u = 0.5 * np.finfo(float).eps
    err = 8 * u * sums
    a3, a2, a1, a0 = np.abs(coef) + err
    partial = (
        18 * a2 * a1 * a0 + 4 * a1**3 + 54 * a3 * a0 * a0,
        18 * a3 * a1 * a0 + 12 * a2 * a2 * a0 + 2 * a2 * a1 * a1,
        18 * a3 * a2 * a0 + 2 * a2 * a2 * a1 + 12 * a3 * a1 * a1,
        18 * a3 * a2 * a1 + 4 * a2**3 + 54 * a3 * a3 * a0,
    )
    return disc, 2.0 * (sum(p * e for p, e in zip(partial, err, strict=True)) + 16 * u * terms)


def _exactly_inside(m, point):
    """Whether ``point`` (2,) is strictly inside C: the discriminant of (9) in rational arithmetic."""
    b, d, h = (Fraction(float(v)) for v in (m.b, m.d, m.h))
    d2, d3 = (Fraction(float(v)) for v in point)
    c3, c2 = d2 * h, d2 * d - b * d3 + b * h * h
    c1, c0 = d2 * h + 2 * b * d * h - b * b * h, d2 * d - b * d3 + b * d * d - b * b * d
    disc = (
        18 * c3 * c2 * c1 * c0 - 4 * c2**3 * c0 + c2 * c2 * c1 * c1 - 4 * c3 * c1**3 - 27 * c3 * c3 * c0 * c0
    )
    return disc > 0


@takes_manipulator
def deltoid_discriminant(m, delta):
    r"""Discriminant of the homogeneous form of the cubic (9) at points ``delta`` (..., 2).

    A quartic in :math:`(\delta_2, \delta_3)` vanishing on :math:`C` (Section III-A),
    positive inside it. The discriminant is
    homogeneous of degree 4 in the coefficients: they are all divided by one number, a power of
    2 near their largest absolute value, so that its sign is right for any finite ``delta``
    (and along a segment it is still a quartic in the parameter, as the planner needs).
    """
    return deltoid_discriminant_unchecked(m, last_axis("delta", delta, 2))


def deltoid_discriminant_unchecked(m, delta):
    r""":func:`deltoid_discriminant` without the input checks, for the planner's inner loop.

    Parameters
    ----------
    m : Manipulator
    delta : ndarray, shape (..., 2)
        Finite :math:`(\delta_2, \delta_3)`, not checked.

    Returns
    -------
    ndarray, shape (...)
        The discriminant of the cubic (9), positive inside :math:`C` (three real roots).
    """
    coef = np.moveaxis(m.cubic_coefficients(delta[..., 0], delta[..., 1]), -1, 0)
    size = float(np.max(np.abs(coef), initial=0.0))
    scale = 2.0 ** -np.frexp(size)[1] if size > 1e60 else 1.0
    return cubic_discriminant_unchecked(*(coef * scale))


# ----------------------------------------------------------------- labels
@takes_manipulator
def assembly_mode_label(m, psi, r, g):
    r"""The label 0, 1, 2 or 3 of a pose in its aspect (Section V).

    Convention (the paper's, made precise). Number the cusps
    :math:`k = 1, 2, 3` by increasing :math:`\psi_\mathrm{cusp}` in
    :math:`[-\pi/2, \pi/2)` (equation (14)); arc :math:`k` of :math:`C` is the
    image of :math:`\Gamma` for :math:`\psi` between cusp :math:`k` and cusp
    :math:`k + 1` (cusp 4 is cusp 1 shifted by :math:`\pi`). A pose whose
    :math:`\Phi(\psi, r)` lies outside :math:`C` has label 0; otherwise its label is
    the arc through which it connects to the label-0 solution of its own
    aspect without meeting a singularity. Poses on a characteristic surface
    (:math:`\Phi(\psi, r)` on :math:`C`, pose off :math:`\Gamma`) get label 0.

    Computation: with :math:`g > 0`, moving :math:`r` away from
    :math:`r_\Gamma(\psi)` at fixed :math:`\psi, g` stays in the aspect and leaves
    :math:`C` at :math:`r = c_\pm(\psi)` (:func:`characteristic_r`); the label is
    the arc (:func:`arc_label`) of that exit point
    (:func:`characteristic_partners`).

    Parameters
    ----------
    m : Manipulator
    psi, r, g : array_like
        Poses, broadcast together.

    Returns
    -------
    int or ndarray of int

    Raises
    ------
    ValueError
        If a pose is singular (:math:`g = 0`, on :math:`\Sigma_2`, or
        :math:`r = r_\Gamma(\psi)`, on :math:`\Sigma_1`): it has no aspect.

    Examples
    --------
    The goal of Section V has label 0 (it maps outside :math:`C`), the start of the paper's
    plan label 3:

    >>> import numpy as np
    >>> from symmetric3rpr import Manipulator
    >>> from symmetric3rpr.assembly_modes import assembly_mode_label
    >>> from symmetric3rpr.example_plan import example_start
    >>> m = Manipulator(1, 0, 1)
    >>> assembly_mode_label(m, np.pi / 4, 1.1, 0.4)
    0
    >>> assembly_mode_label(m, *example_start(m))
    3

    The six solutions at :math:`\rho^2 = (4, 3, 3)` (inside :math:`C`): labels 1, 2, 3, each in
    both aspects:

    >>> poses = m.direct_kinematics([4.0, 3.0, 3.0])
    >>> print(assembly_mode_label(m, *poses.T))  # psi = pi/12, pi/4, 5 pi/12, g < 0 then g > 0
    [3 3 1 1 2 2]
    """
    psi = finite_array("psi", psi)
    r = finite_array("r", r)
    g = finite_array("g", g)
    psi, r, g = np.broadcast_arrays(psi, r, g)
    aspect(m, psi, r, g)  # raises ValueError on a singular pose
    psi, r, g = canonical_pose(psi, r, g)
    flip = g < 0  # representative with g > 0
    psi = np.where(flip, psi + np.pi, psi)
    r = np.where(flip, -r, r)
    above = r > critical_r(m, psi)  # side of Gamma, with g > 0
    chars = characteristic_r(m, psi)
    partners = _partners(m, psi, chars)  # characteristic_partners(m, psi), chars computed once
    c = np.where(above, chars[..., 1], chars[..., 0])
    exit_psi = np.where(above, partners[..., 1], partners[..., 0])
    outside = np.where(above, r >= c, r <= c)
    label = np.where(outside, 0, arc_label(m, exit_psi))
    return int(label) if label.ndim == 0 else label.astype(int)


# --------------------------------------------------- regions, for figures
def _pinch_angles(m):
    r"""Cusp angles over :math:`[0, 2\pi)` where :math:`c_-` resp. :math:`c_+` touches :math:`\Gamma`.

    Returns
    -------
    lower, upper : ndarray, shape (3,) each, ascending in :math:`[0, 2\pi)`
    """
    angles = np.mod(np.concatenate([cusp_angles(m), cusp_angles(m) + np.pi]), 2 * np.pi)
    angles.sort()
    chars = characteristic_r(m, angles)
    rg = critical_r(m, angles)
    lower = np.abs(chars[:, 0] - rg) < np.abs(chars[:, 1] - rg)
    return angles[lower], angles[~lower]


@takes_manipulator
def aspect_regions(m):
    r"""The regions of constant label in each aspect, in the :math:`(\psi, r)` plane with :math:`g > 0`.

    In each aspect (:math:`r < r_\Gamma` or :math:`r > r_\Gamma`, :math:`\psi` over
    a full turn) the band between :math:`\Gamma` and the characteristic curve of
    that side is pinched to a point at three cusp angles, which cut it into
    three regions with labels 1, 2, 3 (Figure 9); beyond the characteristic
    curve is the region of label 0.

    Returns
    -------
    list of dict
        One dict per band region: ``aspect`` (the sign of
        :meth:`Manipulator.aspect` for :math:`g > 0`), ``side`` (``"below"`` or
        ``"above"`` :math:`\Gamma`), ``psi_range`` (start, end) with
        :math:`0 \le` start :math:`< 2\pi` and end :math:`\le` start :math:`+ 2\pi/3`
        up to rounding (it may exceed :math:`2\pi`: wrap it), and ``label``.

    Notes
    -----
    The regions depend on the geometry only: the last :data:`_REGIONS_KEEP` geometries' are kept
    (each call returns new dicts), so that :func:`start_with_label`, which the path explorer calls
    at every re-planning, does not find them again.
    """
    key = (m.b, m.d, m.h)
    kept = _REGIONS_KEPT.get(key)
    if kept is None:
        kept = _REGIONS_KEPT[key] = _regions_of(m)
        while len(_REGIONS_KEPT) > _REGIONS_KEEP:  # the oldest first
            _REGIONS_KEPT.popitem(last=False)
    _REGIONS_KEPT.move_to_end(key)
    return [dict(region) for region in kept]


_REGIONS_KEPT = OrderedDict()  # the last _REGIONS_KEEP answers of aspect_regions, by (b, d, h)
_REGIONS_KEEP = 8


def _regions_of(m):
    """:func:`aspect_regions` computed: a tuple of dicts (not to be changed: they are kept)."""
    lower, upper = _pinch_angles(m)
    sign_bh = np.sign(m.b * m.h)
    out = []
    for side, pinches, col, asp in (("below", lower, 0, sign_bh), ("above", upper, 1, -sign_bh)):
        for i in range(3):
            a, b = pinches[i], pinches[(i + 1) % 3] + (2 * np.pi if i == 2 else 0.0)
            mid = 0.5 * (a + b)
            exit_psi = characteristic_partners(m, mid)[col]
            out.append(
                {
                    "aspect": int(asp),
                    "side": side,
                    "psi_range": (float(a), float(b)),
                    "label": int(arc_label(m, exit_psi)),
                }
            )
    return tuple(out)


@takes_manipulator
def psi_r_label_positions(m, psi_min=0.0, psi_max=2 * np.pi):
    r"""Where to write the labels 0-3 in the :math:`(\psi, r)` plane (Figure 9).

    One position in the middle of each band region of :func:`aspect_regions`
    (midway in :math:`r` between :math:`\Gamma` and the characteristic curve, at
    the middle of its :math:`\psi` range, shifted by :math:`2\pi` into
    ``[psi_min, psi_max]`` when possible), plus, for each aspect, a label 0
    beyond the characteristic curve.

    Returns
    -------
    list of tuple (psi, r, label, aspect)
    """
    psi_min = finite_scalar("psi_min", psi_min)
    psi_max = finite_scalar("psi_max", psi_max)
    if psi_max <= psi_min:
        raise ValueError("psi_max must be greater than psi_min")
    out = []
    for reg in aspect_regions(m):
        mid = 0.5 * sum(reg["psi_range"])
        for shift in (0.0, -2 * np.pi, 2 * np.pi):
            if psi_min <= mid + shift <= psi_max:
                mid += shift
                break
        else:
            continue
        col = 0 if reg["side"] == "below" else 1
        r = 0.5 * (critical_r(m, mid) + characteristic_r(m, mid)[col])
        out.append((float(mid), float(r), reg["label"], reg["aspect"]))
    # Label 0: beyond the characteristic curve, where the band is widest.
    psi = np.linspace(psi_min, psi_max, 721)
    chars = characteristic_r(m, psi)
    rg = critical_r(m, psi)
    gap = 0.25 * (chars[:, 1] - chars[:, 0])
    sign_bh = int(np.sign(m.b * m.h))
    i = int(np.argmax(rg - chars[:, 0]))
    out.append((float(psi[i]), float(chars[i, 0] - gap[i]), 0, sign_bh))
    i = int(np.argmax(chars[:, 1] - rg))
    out.append((float(psi[i]), float(chars[i, 1] + gap[i]), 0, -sign_bh))
    return out


@takes_manipulator
def nu_section_label_positions(m, nu):
    r"""Where to write the labels in the section :math:`\nu = k` (Figure 8).

    Arc labels 1-3 just outside the middle of each arc of :math:`C` (on the ray
    from :func:`deltoid_center`, 1.2 times as far as the arc); the region
    label 0 between :math:`C` and the section of :math:`S_2` (where the label-0
    solution exists), on the ray from :func:`deltoid_center` halfway between a
    cusp and the middle of an arc where that gap is widest. All in the
    :math:`(\delta_2, \delta_3)` plane.

    Returns
    -------
    dict
        ``{0: (x, y), 1: (x, y), 2: (x, y), 3: (x, y)}``.
    """
    sec = nu_section(m, nu, n=1441)
    center = deltoid_center(m)
    _, points, _ = arc_midpoints(m)
    scale = np.max(np.linalg.norm(sec.deltoid - center, axis=-1))
    out = {k + 1: tuple(center + 1.2 * (points[k] - center)) for k in range(3)}

    def radius(curve, angle):
        rel = curve[~np.isnan(curve[:, 0])] - center
        if len(rel) == 0:
            return np.inf
        diff = np.abs(np.angle(np.exp(1j * (np.arctan2(rel[:, 1], rel[:, 0]) - angle))))
        close = diff < 0.02
        return float(np.min(np.hypot(*rel[close].T))) if np.any(close) else np.inf

    angle = lambda p: float(np.arctan2(*(p - center)[::-1]))  # noqa: E731
    tips = [angle(p) for p in cusp_points(m)] + [angle(p) for p in points]
    tips.sort()
    best = None
    for a, b in zip(tips, tips[1:] + [tips[0] + 2 * np.pi], strict=True):
        mid = 0.5 * (a + b)
        rc, rs = radius(sec.deltoid, mid), radius(sec.s2, mid)
        if not np.isfinite(rs):
            rs = rc + 0.8 * scale
        if best is None or rs - rc > best[0]:
            best = (rs - rc, rc, mid)
    gap, rc, mid = best
    out[0] = tuple(center + (rc + 0.5 * gap) * np.array([np.cos(mid), np.sin(mid)]))
    return dict(sorted(out.items()))


@takes_manipulator
def start_with_label(m, aspect, label, nu=6.0):
    r"""A pose with the given label in the given aspect, in the middle of its region (Section V).

    In the :math:`(\psi, r)` plane with :math:`g > 0` the band between
    :math:`\Gamma` (equation (11)) and the characteristic curve on one side is
    cut into the regions of labels 1, 2, 3
    (:func:`symmetric3rpr.assembly_modes.aspect_regions`, Figure 9); label 0
    lies beyond the characteristic curve. The pose takes :math:`\psi` in the
    middle of the region's range and :math:`r` midway between :math:`\Gamma` and
    the characteristic curve (for label 0, that far again beyond the curve),
    and :math:`g > 0` such that :math:`\nu =` ``nu``, or :math:`g = 0.3 \max(b, |d|, |h|)` (0.3 for
    the paper's example) if that is lower. For label 3 in the goal's aspect of the paper's example this is
    :func:`symmetric3rpr.example_plan.example_start`.

    Parameters
    ----------
    m : Manipulator
    aspect : {-1, 1}
    label : {0, 1, 2, 3}
    nu : float
        The level :math:`\nu = \rho_1^2 + \rho_2^2 + \rho_3^2` wanted for the pose.

    Returns
    -------
    ndarray, shape (3,)
        :math:`(\psi, r, g)` with :math:`\psi \in [-\pi/2, \pi/2)`.
    """
    aspect = choice("aspect", aspect, (-1, 1))
    label = choice("label", label, (0, 1, 2, 3))
    nu = finite_scalar("nu", nu)
    regions = [reg for reg in aspect_regions(m) if reg["aspect"] == aspect]
    region = next((reg for reg in regions if reg["label"] == label), regions[0])
    psi = 0.5 * sum(region["psi_range"])
    col = 0 if region["side"] == "below" else 1
    gamma, char = float(critical_r(m, psi)), float(characteristic_r(m, psi)[col])
    r = 0.5 * (gamma + char) if label else char + 0.5 * (char - gamma)
    g2 = float(g_squared_from_nu(nu, m.deltas(psi, r), r))
    least = 0.3 * m.size  # off Sigma_2 by a length of the manipulator's (its size)
    g = float(np.sqrt(g2)) if g2 > least * least else least
    return np.array([float(v) for v in canonical_pose(psi, r, g)])


# ------------------------------------------------- one pose, one joint point
def _one_pose(name, pose):
    pose = last_axis(name, pose, 3)
    if pose.shape != (3,):
        raise ValueError(f"{name} must be one pose (psi, r, g), shape (3,), got shape {pose.shape}")
    return pose


@takes_manipulator
def classify_pose(m, pose):
    r"""Aspect, label and singularity of one pose (Sections III and V).

    Parameters
    ----------
    m : Manipulator
    pose : array_like, shape (3,)
        :math:`(\psi, r, g)`.

    Returns
    -------
    dict
        ``singular``: ``None``, ``"Sigma1"`` or ``"Sigma2"``
        (:func:`symmetric3rpr.singularities.singular_on`, tolerance
        :func:`~symmetric3rpr.singularities.singular_tolerance`); ``aspect``: +1 or -1
        (:func:`symmetric3rpr.singularities.aspect`) and ``label``: 0-3
        (:func:`assembly_mode_label`), both ``None`` when the pose is singular.
    """
    pose = _one_pose("pose", pose)
    where = singular_on(m, pose)
    if where is not None:
        return {"aspect": None, "label": None, "singular": where}
    return {"aspect": int(aspect(m, *pose)), "label": int(assembly_mode_label(m, *pose)), "singular": None}


@takes_manipulator
def classified_solutions(m, rho_sq):
    r"""The distinct real solutions of the direct kinematics at one joint point, classified.

    The solutions of :meth:`~symmetric3rpr.kinematics.Manipulator.direct_kinematics`
    (Section II: the cubic (9), (10), (4)), a pose kept once when it appears twice (on
    :math:`\Sigma_2`, :math:`g = \pm 0`; at a double root of (9), on :math:`\Sigma_1`),
    each with its aspect and label (:func:`classify_pose`).

    Parameters
    ----------
    m : Manipulator
    rho_sq : array_like, shape (3,)
        :math:`(\rho_1^2, \rho_2^2, \rho_3^2)`.

    Returns
    -------
    list of dict
        ``pose`` (tuple of 3 floats, :math:`\psi \in [-\pi/2, \pi/2)`), ``aspect``
        (+1, -1 or ``None``), ``label`` (0-3, or ``None`` when singular), ``singular``
        (as :func:`classify_pose`). In the order of the direct kinematics (by :math:`\psi`, then :math:`g`).
        Exactly the solutions of ``rho_sq`` where its :math:`(\delta_2, \delta_3)` is farther from
        :math:`C` than :data:`~symmetric3rpr.kinematics.EXACT_DISTANCE`
        :math:`\varepsilon\,(w_C + \max_i\rho_i^2)` (the Notes of the direct kinematics); closer,
        a joint point outside :math:`C` may also get the two poses of a double root of (9), on
        :math:`\Sigma_1` (``singular`` ``"Sigma1"``), as a point of :math:`C` has them.
    """
    rho_sq = last_axis("rho_sq", rho_sq, 3)
    if rho_sq.shape != (3,):
        raise ValueError(f"rho_sq must be one joint point, shape (3,), got shape {rho_sq.shape}")
    poses = m.direct_kinematics(rho_sq)
    poses = poses[np.isfinite(poses[:, 0])]
    distinct = []
    # the same pose to the tolerance of singular_on: psi to SINGULAR_TOL, r and g to singular_tolerance(m)
    unit = np.array([SINGULAR_TOL, singular_tolerance(m), singular_tolerance(m)])
    for p in poses:  # at most six
        if not any(np.all(np.abs(p - q) <= unit) for q in distinct):
            distinct.append(p)
    return [{"pose": tuple(float(v) for v in p), **classify_pose(m, p)} for p in distinct]


@takes_manipulator
def require_regular(m, name, pose):
    r"""Raise ValueError naming ``name`` unless a pose is regular and off the characteristic surfaces.

    Singular: on :math:`\Sigma_2` (:math:`g = 0`) or :math:`\Sigma_1`
    (:math:`r = r_\Gamma(\psi)`, equation (11)). A pose on a characteristic surface
    (:math:`r = c_\pm(\psi)`, :func:`characteristic_r`) is regular, but its joint point
    lies on :math:`C`, where another solution of the direct kinematics is singular and
    the label changes: no plan starts or ends there. Both within
    :func:`~symmetric3rpr.singularities.singular_tolerance` (relative to the manipulator's size).

    Parameters
    ----------
    m : Manipulator
    name : str
        The name of the pose in the message (e.g. ``"start"``).
    pose : array_like, shape (3,)
    """
    pose = _one_pose(name, pose)
    where = singular_on(m, pose)
    if where == "Sigma2":
        raise ValueError(f"the {name} pose is singular: g = 0, on Σ2 (Sigma_2). Move g away from 0")
    if where == "Sigma1":
        raise ValueError(f"the {name} pose is singular: r = r_Γ(ψ), on Σ1 (Sigma_1). Move r")
    psi, r, _ = canonical_pose(*pose)
    if np.min(np.abs(characteristic_r(m, psi) - r)) < singular_tolerance(m):
        raise ValueError(
            f"the {name} pose is on a characteristic surface: its joint point is on S1 "
            f"(the curve C), the boundary between two labels. Move r or ψ"
        )


@takes_manipulator
def pose_values(m, pose):
    r"""The joint-space numbers of a pose, as printed in Figure 10.

    :math:`\rho_i` from equations (4)-(6), :math:`\nu = \sum\rho_i^2`,
    :math:`(\delta_2, \delta_3)` from equations (7)-(8), the label of Section V
    and the aspect.

    Parameters
    ----------
    m : Manipulator
    pose : array_like, shape (3,)
        A regular pose (ValueError if singular: it has no aspect).

    Returns
    -------
    dict
        ``rho`` (3,), ``nu``, ``delta`` (2,), ``label``, ``aspect``.
    """
    psi, r, g = (float(v) for v in _one_pose("pose", pose))
    rho_sq = m.leg_lengths_squared(psi, r, g)
    nu, delta = nu_delta_from_joint(rho_sq)
    return {
        "rho": np.sqrt(rho_sq),
        "nu": float(nu),
        "delta": delta,
        "label": int(assembly_mode_label(m, psi, r, g)),
        "aspect": int(aspect(m, psi, r, g)),
    }


# ----------------------------------------------------------------- checks of Section V's description
@takes_manipulator
def characteristic_discriminant(m, psi):
    r"""The discriminant of the cubic (9) at :math:`\Phi(\psi, c_\pm(\psi))`, normalised: 0 on the characteristic curves.

    The characteristic curves :math:`r = c_\pm(\psi)` (:func:`characteristic_r`) are the poses off
    :math:`\Gamma` that :math:`\Phi` (equations (7)-(8)) maps onto :math:`C`, where (9) has a double
    root: its discriminant vanishes there. It is divided by
    :math:`(|a_3| + |a_2| + |a_1| + |a_0|)^4` (it is homogeneous of degree 4 in the coefficients),
    so its evaluation rounds by a few units; the rounding of the curve itself adds the change of
    the discriminant over a few roundings of :math:`r`, large where the terms of :math:`c_\pm`
    cancel (thin triangles: they are divided by :math:`4|h|`). At :math:`(2, 2, 0.05)` the value is
    about :math:`2 \cdot 10^3` units of rounding at :math:`\psi = 0` (re-measured and bounded in
    ``tests/test_assembly_modes.py``).

    Parameters
    ----------
    m : Manipulator
    psi : array_like
        Angles, any shape.

    Returns
    -------
    ndarray, shape psi.shape + (2,)
        At :math:`c_-` and at :math:`c_+`.
    """
    psi = finite_array("psi", psi)
    curves = characteristic_r(m, psi)
    cubic = np.moveaxis(m.cubic_coefficients(*np.moveaxis(m.deltas(psi[..., None], curves), -1, 0)), -1, 0)
    return cubic_discriminant_unchecked(*cubic) / np.sum(np.abs(cubic), axis=0) ** 4


@takes_manipulator
def section_label_counts(m, nu, delta):
    r"""How many real solutions of each label each aspect has, at points of the section :math:`\nu` (Section V).

    The joint point of :math:`(\nu, \delta_2, \delta_3)` (:func:`~symmetric3rpr.coordinates.joint_from_nu_delta`)
    is solved by the direct kinematics; each solution off :math:`\Sigma_2` (:math:`|g|` above
    :func:`~symmetric3rpr.singularities.singular_tolerance`) is sorted by its aspect (the sign of
    :math:`\det J`) and its label (:func:`assembly_mode_label`).

    Parameters
    ----------
    m : Manipulator
    nu : float
    delta : array_like, shape (n, 2)
        Points :math:`(\delta_2, \delta_3)` whose joint points are in the positive orthant.

    Returns
    -------
    ndarray of int, shape (n, 2, 4)
        ``[i, a, k]``: the number of solutions at point ``i`` in aspect ``+1`` (``a = 0``) or
        ``-1`` (``a = 1``) with label ``k``.

    Raises
    ------
    ValueError
        A joint point not in the positive orthant, or a point on :math:`C` to rounding (some
        within about :math:`10^{-12}` of its size), where two solutions coincide on
        :math:`\Sigma_1` (:math:`\det J = 0`, in no aspect).
    """
    delta = last_axis("delta", delta, 2).reshape(-1, 2)
    rho_sq = joint_from_nu_delta(level("nu", nu, 1e10, length_scale(m), "length_scale(m)"), delta)
    if np.any(rho_sq <= 0):
        raise ValueError("delta must give joint points with every rho_i^2 > 0 at this nu")
    solutions = m.direct_kinematics(rho_sq)  # (n, 6, 3), NaN rows where fewer
    real = ~np.isnan(solutions[..., 0])
    real[real] = np.abs(solutions[real][:, 2]) > singular_tolerance(m)
    which = np.zeros(real.shape, int)
    label = np.zeros(real.shape, int)
    try:
        which[real] = (aspect(m, *solutions[real].T) < 0).astype(int)
    except ValueError:  # a double root on Sigma_1: the point is on C to rounding
        raise ValueError(
            "delta must give points off C (the deltoid, Sigma_1): at a point on it to rounding two "
            "solutions coincide with det J = 0 and belong to no aspect"
        ) from None
    label[real] = assembly_mode_label(m, *solutions[real].T)
    counts = np.zeros((len(delta), 2, 4), int)
    point = np.broadcast_to(np.arange(len(delta))[:, None], real.shape)
    np.add.at(counts, (point[real], which[real], label[real]), 1)
    return counts


@takes_manipulator
def labels_as_described(m, nu, delta):
    r"""Whether each aspect has the solutions Section V describes, at points of the section :math:`\nu`.

    Inside :math:`C` (:func:`inside_deltoid`, the sign of the discriminant of (9)): three solutions
    in each aspect, labelled 1, 2, 3. Outside: at most one, labelled 0 (between :math:`C` and
    :math:`S_2` one, beyond :math:`S_2` none). Counted by :func:`section_label_counts`.

    Parameters
    ----------
    m : Manipulator
    nu : float
    delta : array_like, shape (n, 2)
        Points off :math:`C` and off :math:`S_2` (on them solutions coincide).

    Returns
    -------
    ndarray of bool, shape (n, 2)
        Per point and aspect (``+1``, ``-1``).
    """
    counts = section_label_counts(m, nu, delta)
    inside = inside_deltoid(m, np.asarray(delta, float).reshape(-1, 2))[:, None]
    three = np.all(counts == [0, 1, 1, 1], axis=-1)
    at_most_one_zero = (counts[..., 0] <= 1) & np.all(counts[..., 1:] == 0, axis=-1)
    return np.where(inside, three, at_most_one_zero)
