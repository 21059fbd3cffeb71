r"""The manipulator and its kinematics (Section II of the paper).

The base triangle is :math:`A_1 = (0, 0)`, :math:`A_2 = (b, 0)`,
:math:`A_3 = (d, h)`; the platform is its mirror image, with
:math:`B_2 = (b, 0)` and :math:`B_3 = (d, -h)` in the platform's own frame.
A pose is the glide reflection :math:`(\psi, r, g)` of
:mod:`symmetric3rpr.coordinates`.

The direct kinematics follows the paper: the cubic (9) in
:math:`t = \tan\psi`, then :math:`r` from (10), then :math:`g` from (4). It is
solved in closed form for all joint points at once; the cubic is written in a
rotated angle so that :math:`\psi = \pm\pi/2` (where (9) loses its leading
term) is an ordinary root.
"""

from __future__ import annotations

import numpy as np

from ._validation import (
    GEOMETRY_MAX,
    GEOMETRY_MIN,
    MAX_ABS,
    ManipulatorBase,
    finite_array,
    flag,
    geometry,
    last_axis,
    root_bound,
)

__all__ = ["Manipulator", "real_cubic_roots", "EXACT_DISTANCE", "GEOMETRY_MIN", "GEOMETRY_MAX", "MAX_ABS"]

# Rotations psi0 tried for the cubic; the best conditioned one is kept per point.
_ROTATIONS = np.array([0.0, np.pi / 4, np.pi / 2, 3 * np.pi / 4])
_SQRT8 = np.sqrt(8.0)
_BLOCK = 8192  # points solved together by direct_kinematics (temporaries stay in cache)
_EPS64 = 64.0 * np.finfo(float).eps
EXACT_DISTANCE = 1000.0
r"""Counts of the direct kinematics are exact farther from :math:`C` than this many times the rounding.

At joint points whose :math:`(\delta_2, \delta_3)` lies farther from :math:`C` than
``EXACT_DISTANCE * eps * (w_C + max(rho_sq))`` (``eps`` the machine epsilon, :math:`w_C` the larger
side of the bounding box of :math:`C`), :meth:`Manipulator.direct_kinematics` and
:func:`symmetric3rpr.cells.solution_count` return exactly as many solutions as the leg lengths
have (off :math:`S_2`). A measured figure, with a margin: the largest distance of a wrong count
on random geometries was 304 (the thorough profile of the test
``tests/test_kinematics.py::test_counts_near_c_against_an_exact_counter``, which re-measures it
against exact rational arithmetic at points 1e-8 to 1e-13 of :math:`w_C` from :math:`C`: 6,024
points, 4,742 of them beyond the bound and all exact there, 9 of the 1,282 within it wrong).
"""
_U = 0.5 * np.finfo(float).eps  # unit roundoff
_TINY = 1e-300
_HALF_SQRT3 = np.sqrt(3.0) / 2.0
_COS = np.cos(_ROTATIONS)
_SIN = np.sin(_ROTATIONS)


def real_cubic_roots(a3, a2, a1, a0, sort=True, leading_axis=False, near_double=0.0, polish=True):
    r"""Real roots of :math:`a_3 t^3 + a_2 t^2 + a_1 t + a_0`, vectorised.

    The solver of the cubic (9) (Section II, step 1 of the direct kinematics).

    Closed form (trigonometric for three real roots, Cardano otherwise),
    followed by a guarded Newton step. A discriminant within rounding of zero
    counts as a double root, so a pair of close real roots is not lost.

    Parameters
    ----------
    a3, a2, a1, a0 : array_like
        Coefficients, broadcast together; ``a3`` must not vanish, and the roots must be at
        most about :math:`10^{50}` in size: :math:`|a_2| \le 10^{50}|a_3|`,
        :math:`|a_1| \le 10^{100}|a_3|`, :math:`|a_0| \le 10^{150}|a_3|`
        (``_validation.root_bound``; beyond, the closed form would overflow:
        a ValueError naming the coefficients).
    sort : bool
        Sort the roots ascending (NaN last).
    leading_axis : bool
        Return the roots along a first axis, shape (3, ...), instead of a last one.
    near_double : float or array_like
        Where there is one real root and a complex pair whose imaginary part is at most
        ``near_double * (1 + |real part|)`` and at whose real part the monic polynomial is at
        most ``near_double**2 * (1 + |real part|)**3``, return that real part twice, as a double
        root. Rounding of the coefficients turns a true double root into such a pair: for the
        monic coefficients known to ``e``, ``near_double = sqrt(3 e)`` (the pair
        :math:`x \pm iy` of a monic cubic has :math:`P'(x) = y^2`, and a change of the
        coefficients by ``e`` changes :math:`P'(x)` by up to :math:`3 e (1 + |x|)^2`).
        Broadcast with the coefficients.
    polish : bool
        Follow the closed form by one guarded Newton step.

    Returns
    -------
    ndarray, shape (..., 3)
        The real roots, NaN where there are fewer than three.

    Examples
    --------
    >>> from symmetric3rpr.kinematics import real_cubic_roots
    >>> print(real_cubic_roots(1, -6, 11, -6))  # (t - 1)(t - 2)(t - 3)
    [1. 2. 3.]
    >>> print(real_cubic_roots(1, 0, 1, 0))  # t (t^2 + 1): one real root
    [ 0. nan nan]
    """
    a3, a2, a1, a0 = np.broadcast_arrays(
        *(finite_array(k, v) for k, v in (("a3", a3), ("a2", a2), ("a1", a1), ("a0", a0)))
    )
    if np.any(a3 == 0):
        raise ValueError("a3 must not vanish: the polynomial must be a cubic")
    root_bound(a3, a2, a1, a0)
    sort, leading_axis = flag("sort", sort), flag("leading_axis", leading_axis)
    polish = flag("polish", polish)
    near_double = finite_array("near_double", near_double)
    if np.any(near_double < 0):
        raise ValueError(f"near_double must be nonnegative, got {near_double!r}")
    return _real_cubic_roots(a3, a2, a1, a0, sort, leading_axis, near_double, polish)


def _real_cubic_roots(a3, a2, a1, a0, sort, leading_axis, near_double, polish, coef_err=None):
    """:func:`real_cubic_roots` without the input checks (float arrays of one shape)."""
    # Written for speed (this is the inner loop of the direct kinematics): selections
    # are arithmetic on masks where that is exact, np.where only where NaN must pass.
    inv = 1.0 / a3
    p2, p1, p0 = a2 * inv, a1 * inv, a0 * inv
    shift = p2 * (1.0 / 3.0)
    P = p1 - p2 * shift
    Q = (2.0 * shift * shift - p1) * shift + p0
    half_q = 0.5 * Q
    third_p = P * (1.0 / 3.0)
    cube = third_p * third_p * third_p
    hq2 = half_q * half_q
    disc = hq2 + cube  # < 0: three distinct real roots, > 0: one (and a complex pair)
    if coef_err is None:
        three = disc <= _EPS64 * (hq2 + np.abs(cube))
    else:
        # The sign of disc decides wherever it exceeds its error bound; within the bound the
        # roots are three real ones (a double root), so no real double root is lost.
        three = disc <= 0.0
        band = _near_double_band(inv, coef_err, p2, p1, p0, shift, half_q, third_p, hq2, cube, disc)

    with np.errstate(invalid="ignore", divide="ignore", over="ignore"):
        # Three real roots: u = 2 sqrt(-P/3) cos((theta - 2 pi k)/3).
        neg = np.maximum(-third_p, 0.0)
        msq = np.sqrt(neg)
        arg = -half_q / (msq * neg + _TINY)
        theta = np.arccos(np.minimum(np.maximum(arg, -1.0), 1.0)) * (1.0 / 3.0)
        ct = np.cos(theta)  # theta in [0, pi/3]: its sine is nonnegative
        st = np.sqrt(np.maximum(1.0 - ct * ct, 0.0)) * _HALF_SQRT3
        two_m = 2.0 * msq
        half = -0.5 * ct
        # One real root: numerically stable Cardano (A = 0 only when P = Q = 0).
        A = -np.copysign(np.cbrt(np.abs(half_q) + np.sqrt(np.maximum(disc, 0.0))), Q)
        single = A - third_p / (A + (A == 0))
    roots = np.empty((3,) + a3.shape)
    # Not single + three * (two_m * ct - single): where Q is tiny but not 0 (roots in arithmetic
    # progression, as t = 0, -1, -2 from round inputs), single ~ |P| / cbrt(|Q|) is huge (2e102 at
    # Q = 7e-309) and the blend cancels the root away.
    roots[0] = np.where(three, two_m * ct, single)
    pair = np.nan
    if coef_err is not None:
        if band.size:
            # disc > 0 within its bound: the complex pair -u1/2 +- iy (y within rounding of 0)
            # is returned as the double root -u1/2; disc <= 0 is already three real roots.
            pair = np.full(three.shape, np.nan)
            pair.reshape(-1)[band] = -0.5 * single.reshape(-1)[band]
    elif np.any(near_double > 0):
        # The other roots of u^3 + P u + Q with real root u1: -u1/2 +- i sqrt(3 u1^2/4 + P).
        # re is the pair's real part in the shifted variable u = t + shift; the limit is relative
        # to the real part x = re - shift of the roots themselves.
        re = -0.5 * single
        imag_sq = 0.75 * single * single + P
        x = re - shift
        lim = near_double * (1.0 + np.abs(x))
        close = (imag_sq <= lim * lim) & ~three
        idx = np.flatnonzero(close)
        if idx.size:  # rare: only near the curve C; the test is made at those points only
            xs = x.reshape(-1)[idx]
            value = ((xs + p2.reshape(-1)[idx]) * xs + p1.reshape(-1)[idx]) * xs + p0.reshape(-1)[idx]
            # within the rounding of the coefficients
            ax = 1.0 + np.abs(xs)
            nd = np.broadcast_to(near_double, close.shape).reshape(-1)[idx]
            keep = idx[np.abs(value) <= nd * nd * (ax * ax * ax)]
            pair = np.full(close.shape, np.nan)
            pair.reshape(-1)[keep] = re.reshape(-1)[keep]
    roots[1] = np.where(three, two_m * (half + st), pair)
    roots[2] = np.where(three, two_m * (half - st), pair)
    roots -= shift

    if polish:
        # One Newton step on the monic polynomial, kept only where it helps.
        f = ((roots + p2) * roots + p1) * roots + p0
        df = (3.0 * roots + 2.0 * p2) * roots + p1
        with np.errstate(invalid="ignore", divide="ignore"):
            step = f / df
        # A polish moves a root by less than its size: a larger step (where df ~ 0) is none, and
        # would overflow the cube below for roots near the bound (ROOT_BOUNDS).
        new = roots - np.where(np.abs(step) <= 1.0 + np.abs(roots), step, 0.0)
        fn = ((new + p2) * new + p1) * new + p0
        roots = np.where(np.abs(fn) < np.abs(f), new, roots)
    if not leading_axis:
        roots = np.moveaxis(roots, 0, -1)
    return np.sort(roots, axis=0 if leading_axis else -1) if sort else roots


def _monic_errors(rel, a):
    """Error bound of a monic coefficient ``a`` (``|a|``) of a cubic whose coefficients are
    known to ``rel`` times its leading one: to first order ``rel (1 + |a|)``, doubled rounding."""
    return rel * (1.0 + a) + (2.0 * _U) * a


def _discriminant_error(rel, s, a1, a0, half_q, third_p, hq2, cube):
    r"""Running error bound of :math:`D = (Q/2)^2 + (P/3)^3`, the discriminant of the depressed cubic.

    The monic cubic :math:`t^3 + p_2 t^2 + p_1 t + p_0` is depressed by :math:`t = u - s`,
    :math:`s = p_2/3`: :math:`P = p_1 - 3s^2`, :math:`Q = 2s^3 - p_1 s + p_0`. Its coefficients
    are known to :func:`_monic_errors` (``rel`` the error of the cubic's coefficients divided by
    its leading one); ``s, a1, a0`` are :math:`|s|, |p_1|, |p_0|`. The errors of :math:`P, Q`
    are their first-order propagation plus the rounding of their own evaluation (``4u`` and
    ``10u`` times the sum of the absolute values of their terms, ``u`` the unit roundoff); that
    of :math:`D` is the exact propagation of those (second and third order included) plus
    ``6u`` (:math:`(Q/2)^2 + |P/3|^3`). Every argument may be a scalar that bounds the array it
    stands for: the bound then holds for every point. Where it overflows (joint points of
    :math:`10^{70}` and more for a manipulator of size 1, whose cubic has coefficients of
    :math:`10^{70}` times its leading one) it is inf: the sign of :math:`D` is not trusted there,
    and a complex pair counts as a double root.
    """
    with np.errstate(over="ignore", invalid="ignore"):
        e2, e1, e0 = _monic_errors(rel, 3.0 * s), _monic_errors(rel, a1), _monic_errors(rel, a0)
        ss = s * s
        err_p = e1 + 2.0 * s * e2 + (4.0 * _U) * (a1 + 3.0 * ss)
        err_q = e0 + s * e1 + (2.0 * ss + a1 / 3.0) * e2 + (10.0 * _U) * (2.0 * ss * s + a1 * s + a0)
        err_t = err_p / 3.0  # of P/3
        at = np.abs(third_p)
        bound = (
            (np.abs(half_q) + 0.25 * err_q) * err_q
            + ((3.0 * at + 3.0 * err_t) * at + err_t * err_t) * err_t
            + (6.0 * _U) * (hq2 + np.abs(cube))
        )
    return np.where(np.isnan(bound), np.inf, bound)


def _near_double_band(inv, coef_err, p2, p1, p0, shift, half_q, third_p, hq2, cube, disc):
    r"""Flat indices of the points whose depressed discriminant is positive but within its error bound.

    There (9) has a complex pair that a change of its coefficients within ``coef_err`` (absolute)
    could make a double real root. The bound is :func:`_discriminant_error`; it is first
    evaluated with the largest monic coefficients of the block (one bound valid for every point,
    a cheap filter), then point by point at the few points it leaves, all near :math:`C`.
    """
    rel = coef_err * np.abs(inv)
    rel = rel * (1.0 + 4.0 * rel)  # first order in rel: a margin for the second
    s, a1, a0 = np.abs(shift), np.abs(p1), np.abs(p0)
    top = (float(np.max(v, initial=0.0)) for v in (rel, s, a1, a0))  # initial: an empty block
    coarse = _discriminant_error(*top, half_q, third_p, hq2, cube)
    idx = np.flatnonzero((disc > 0.0) & (disc <= coarse))
    if idx.size:  # rare: only near the curve C
        take = (rel, s, a1, a0, half_q, third_p, hq2, cube, disc)
        flat = (np.broadcast_to(v, inv.shape).reshape(-1)[idx] for v in take)
        rel, s, a1, a0, half_q, third_p, hq2, cube, disc = flat
        idx = idx[disc <= _discriminant_error(rel, s, a1, a0, half_q, third_p, hq2, cube)]
    return idx


def _has_partner(psi, k, within=1e-6):
    """Where root ``k`` of ``psi`` (3, n) is within ``within`` of another root, modulo pi."""
    out = np.zeros(psi.shape[1:], dtype=bool)
    for j in range(3):
        if j != k:
            with np.errstate(invalid="ignore"):
                out |= np.abs(np.mod(psi[k] - psi[j] + np.pi / 2, np.pi) - np.pi / 2) <= within
    return out


class Manipulator(ManipulatorBase):
    r"""A symmetric planar 3-RPR manipulator.

    Parameters
    ----------
    b : float
        Length :math:`A_1A_2` (and :math:`B_1B_2`); must be positive.
    d, h : float
        Coordinates :math:`A_3 = (d, h)` in the base frame; :math:`h \neq 0`
        (a flat triangle has no direct kinematics of this kind).

    Notes
    -----
    Real numbers only (TypeError for strings, booleans, complex numbers, ``None``). The
    accepted geometries (ValueError otherwise, naming the parameter) are
    ``GEOMETRY_MIN <= b <= GEOMETRY_MAX``, ``GEOMETRY_MIN <= |h| <= GEOMETRY_MAX`` and
    ``|d| <= GEOMETRY_MAX``, with ``GEOMETRY_MIN = 1e-6`` and ``GEOMETRY_MAX = 1e6``
    (:mod:`symmetric3rpr._validation`): the terms of (9), (11) and (14) stay within
    floating point. Poses and joint points are numbers of absolute value at most
    ``MAX_ABS = 1e100``, so that products of three of them stay finite.

    Examples
    --------
    The example of the paper, Section III-C:

    >>> m = Manipulator(1.0, 0.0, 1.0)
    >>> m.leg_lengths_squared(np.pi / 4, 1.1, 0.4).round(4)
    array([5.48  , 1.2575, 1.2575])

    The readers of the later sections are methods too (:mod:`symmetric3rpr.singularities`,
    :mod:`symmetric3rpr.cusps`, :mod:`symmetric3rpr.assembly_modes`):

    >>> m
    Manipulator(b=1, d=0, h=1)
    >>> print((m.cusp_angles() * 12 / np.pi).round(6))  # -5 pi/12, -pi/12, pi/4
    [-5. -1.  3.]
    >>> print(m.bifurcation_values().round(6))  # 1/8, 1/8, 2
    [0.125 0.125 2.   ]
    """

    def __init__(self, b, d, h):
        self.b, self.d, self.h = geometry(b, d, h)

    def __repr__(self):
        return f"Manipulator(b={self.b:g}, d={self.d:g}, h={self.h:g})"

    def __eq__(self, other):
        if not isinstance(other, Manipulator):
            return NotImplemented
        return (self.b, self.d, self.h) == (other.b, other.d, other.h)

    def __hash__(self):
        return hash((self.b, self.d, self.h))

    # ------------------------------------------------------------------ geometry
    @property
    def size(self):
        r"""The manipulator's size :math:`\max(b, |d|, |h|)`, a float: the length to which its
        tolerances are relative (that of :math:`(kb, kd, kh)` is :math:`k` times that of
        :math:`(b, d, h)`; 1 for the paper's example)."""
        return max(self.b, abs(self.d), abs(self.h))

    @property
    def base(self):
        """Base vertices :math:`A_1, A_2, A_3`, array (3, 2), in the base frame."""
        return np.array([[0.0, 0.0], [self.b, 0.0], [self.d, self.h]])

    @property
    def platform_local(self):
        """Platform vertices :math:`B_1, B_2, B_3`, array (3, 2), in the platform's frame."""
        return np.array([[0.0, 0.0], [self.b, 0.0], [self.d, -self.h]])

    def platform(self, psi, r, g):
        r"""Platform vertices in the base frame, array (..., 3, 2).

        :math:`B_i = S(A_i)` with :math:`S` the glide reflection :math:`(\psi, r, g)`.
        """
        psi, r, g = self._pose(psi, r, g)
        c, s = np.cos(psi)[..., None], np.sin(psi)[..., None]
        A = self.base
        dist = A[:, 0] * c + A[:, 1] * s - r[..., None]  # signed distance to Delta
        x = A[:, 0] - 2.0 * dist * c - 2.0 * g[..., None] * s
        y = A[:, 1] - 2.0 * dist * s + 2.0 * g[..., None] * c
        return np.stack([x, y], axis=-1)

    # ------------------------------------------------------------- kinematics
    def _axis_offsets(self, psi):
        r"""Distances along the normal of :math:`\Delta`: :math:`b\cos\psi` and
        :math:`d\cos\psi + h\sin\psi` (the terms of (5)-(6))."""
        c, s = np.cos(psi), np.sin(psi)
        return self.b * c, self.d * c + self.h * s

    def axis_offsets(self, psi):
        r"""The distances :math:`b\cos\psi` and :math:`d\cos\psi + h\sin\psi` of equations (5)-(6).

        The terms :math:`a_2, a_3` with :math:`\rho_2^2 = 4((a_2 - r)^2 + g^2)`,
        :math:`\rho_3^2 = 4((a_3 - r)^2 + g^2)` and :math:`\delta_i = a_i^2 - 2a_ir` (7)-(8).

        Parameters
        ----------
        psi : array_like

        Returns
        -------
        a2, a3 : ndarray
            Shaped as ``psi``.
        """
        return self._axis_offsets(finite_array("psi", psi))

    @staticmethod
    def _pose(psi, r, g):
        psi = finite_array("psi", psi)
        r = finite_array("r", r)
        g = finite_array("g", g)
        return np.broadcast_arrays(psi, r, g)

    def leg_lengths_squared(self, psi, r, g):
        r"""Squared leg lengths :math:`(\rho_1^2, \rho_2^2, \rho_3^2)`, equations (4)-(6).

        Parameters
        ----------
        psi, r, g : array_like
            Pose coordinates, broadcast together.

        Returns
        -------
        ndarray, shape (..., 3)

        Examples
        --------
        The goal pose of Section V (Figure 10) has :math:`\rho_1 \approx 2.34` and
        :math:`\rho_2 = \rho_3 \approx 1.12`:

        >>> import numpy as np
        >>> from symmetric3rpr import Manipulator
        >>> m = Manipulator(1, 0, 1)
        >>> print(np.sqrt(m.leg_lengths_squared(np.pi / 4, 1.1, 0.4)).round(2))
        [2.34 1.12 1.12]
        >>> m.leg_lengths_squared([0.0, 0.5], 1.0, 0.2).shape  # two poses
        (2, 3)
        """
        psi, r, g = self._pose(psi, r, g)
        a2, a3 = self._axis_offsets(psi)
        g2 = g * g
        return 4.0 * np.stack([r * r + g2, (a2 - r) ** 2 + g2, (a3 - r) ** 2 + g2], axis=-1)

    def deltas(self, psi, r):
        r""":math:`(\delta_2, \delta_3)`, equations (7)-(8); they do not depend on :math:`g`.

        Returns
        -------
        ndarray, shape (..., 2)
        """
        psi = finite_array("psi", psi)
        r = finite_array("r", r)
        psi, r = np.broadcast_arrays(psi, r)
        a2, a3 = self._axis_offsets(psi)
        return np.stack([a2 * a2 - 2.0 * a2 * r, a3 * a3 - 2.0 * a3 * r], axis=-1)

    def cubic_coefficients(self, delta2, delta3):
        r"""Coefficients of the cubic (9) in :math:`t = \tan\psi`, highest degree first.

        Returns
        -------
        ndarray, shape (..., 4)
        """
        delta2 = finite_array("delta2", delta2)
        delta3 = finite_array("delta3", delta3)
        return np.stack(self._cubic(*np.broadcast_arrays(delta2, delta3)), axis=-1)

    def _cubic(self, delta2, delta3):
        """The four coefficients of (9), highest degree first, as separate arrays."""
        b, d, h = self.b, self.d, self.h
        common = delta2 * d - b * delta3
        return (
            delta2 * h,
            common + b * h * h,
            delta2 * h + (2 * b * d * h - b * b * h),
            common + (b * d * d - b * b * d),
        )

    def _coefficient_error(self, delta2, delta3, delta_err):
        r"""An absolute error bound of the coefficients of (9) computed by :meth:`_cubic` (and flipped).

        Each coefficient is :math:`\delta_2, \delta_3` times slopes of absolute sum at most
        :math:`L = b + |d| + |h|`, plus a constant of the geometry, all terms of absolute sum at
        most :math:`G = bh^2 + 2b|dh| + b^2|h| + bd^2 + b^2|d|`. So a change of :math:`\delta` by
        ``delta_err`` changes it by :math:`L` ``delta_err``, and its evaluation (and the flip
        :math:`\psi_0 = \pi/2` of :meth:`_psi_r_solutions`, which adds two coefficients) rounds by
        at most :math:`8u\,L(|\delta_2| + |\delta_3|) + 10u\,G`, :math:`u` the unit roundoff.
        """
        b, d, h = self.b, abs(self.d), abs(self.h)
        size = b + d + h
        constant = b * h * h + 2.0 * b * d * h + b * b * h + b * d * d + b * b * d
        return size * (delta_err + (8.0 * _U) * (np.abs(delta2) + np.abs(delta3))) + (10.0 * _U) * constant

    def psi_r_solutions(self, delta2, delta3, delta_err=0.0):
        r"""All real :math:`(\psi, r)` with :math:`\Phi(\psi, r) = (\delta_2, \delta_3)`: equations (7)-(10).

        The roots :math:`\psi` of the cubic (9), solved in a rotated angle so that no root is at
        infinity, and :math:`r` of each by (10) (the least-squares solution of (7)-(8), exact at
        :math:`\psi = \pm\pi/2`); the direct kinematics adds :math:`g` by (4).

        Parameters
        ----------
        delta2, delta3 : array_like
            Broadcast together (``delta_err`` with them).
        delta_err : float or array_like
            Non-negative: the absolute rounding of :math:`\delta_2, \delta_3` (besides that of their
            own computation, which is bounded inside). The number of real roots is decided by the
            sign of the discriminant of (9) against its running error bound, with :math:`\delta`
            known to ``delta_err``; within the bound a complex pair counts as a double root (see
            :meth:`direct_kinematics`, which passes :math:`\varepsilon \max_i \rho_i^2`).

        Returns
        -------
        psi, r : ndarray, shape (3, ...)
            NaN where there are fewer than three real solutions.
        """
        delta2, delta3 = np.broadcast_arrays(finite_array("delta2", delta2), finite_array("delta3", delta3))
        delta_err = finite_array("delta_err", delta_err)
        if np.any(delta_err < 0):
            raise ValueError("delta_err must be non-negative")
        shape = delta2.shape
        if delta_err.ndim:
            delta_err = np.broadcast_to(delta_err, shape).reshape(-1)
        psi, r = self._psi_r_solutions(delta2.reshape(-1), delta3.reshape(-1), delta_err)
        return psi.reshape((3, *shape)), r.reshape((3, *shape))

    def _psi_r_solutions(self, delta2, delta3, delta_err=0.0):
        r"""All real :math:`(\psi, r)` with :math:`\Phi(\psi, r) = (\delta_2, \delta_3)`.

        The cubic (9) multiplied by :math:`\cos^3\psi` is a homogeneous cubic
        :math:`P(\cos\psi, \sin\psi)`. It is solved in :math:`\tan(\psi - \psi_0)`
        for the rotation :math:`\psi_0` (among four) with the largest leading
        coefficient, so no root is ever at infinity. :math:`r` is the
        least-squares solution of the two linear equations (7)-(8), which is
        (10) when :math:`\cos\psi` is large and stays exact at
        :math:`\psi = \pm\pi/2`.

        How many real roots: the sign of the discriminant :math:`D` of the depressed monic cubic
        (negative: three distinct real roots, positive: one) decides wherever :math:`|D|` exceeds
        its running error bound (:func:`_discriminant_error`), which follows the rounding of every
        term from :math:`\delta` to :math:`D`, with :math:`\delta_2, \delta_3` known to
        ``delta_err`` (absolute; the rounding of the leg lengths they come from,
        :meth:`direct_kinematics` passes :math:`\varepsilon \max_i \rho_i^2`) and the coefficients
        of (9) to :meth:`_coefficient_error`. Within the bound (:math:`(\delta_2, \delta_3)` on
        :math:`C` to rounding) the roots are returned as three real ones: with :math:`D \le 0`
        the three of the closed form, with :math:`D > 0` the real root and the real part of the
        complex pair twice, a double root. So a real double root (a point of :math:`C`) is never
        lost, and a point outside :math:`C` gets the pair of its neighbours inside only within
        the bound.

        Returns
        -------
        psi, r : ndarray, shape (3, ...)
            NaN where there are fewer than three real solutions.
        """
        p3, p2, p1, p0 = self._cubic(delta2, delta3)
        # Homogeneous P(c, s) = p0 c^3 + p1 c^2 s + p2 c s^2 + p3 s^3, solved in
        # tan(psi - psi0). psi0 = 0 gives (9) itself (leading coefficient p3),
        # psi0 = pi/2 gives its reversal (leading coefficient -p0). Where both are
        # small, a root is near psi = 0 and another near pi/2, and psi0 is chosen
        # among 0, pi/4, pi/2, 3pi/4 for the largest leading coefficient
        # P(-sin psi0, cos psi0).
        ap3, ap0 = np.abs(p3), np.abs(p0)
        flip = ap0 > ap3
        # P(C - tS, S + tC) as a polynomial q3 t^3 + q2 t^2 + q1 t + q0; for
        # psi0 = 0 it is (p3, p2, p1, p0), for psi0 = pi/2 it is (-p0, p1, -p2, p3).
        q3 = p3 - flip * (p0 + p3)
        q2 = p2 + flip * (p1 - p2)
        q1 = p1 - flip * (p2 + p1)
        q0 = p0 + flip * (p3 - p0)
        psi0 = flip * (np.pi / 2)
        C = 1.0 - flip
        S = flip + 0.0
        rotate = np.flatnonzero(np.maximum(ap3, ap0) < 0.25 * np.maximum(np.abs(p1), np.abs(p2)))
        if rotate.size:
            w0, w1, w2, w3 = (np.take(p, rotate) for p in (p0, p1, p2, p3))
            leads = np.stack([w3 * _SQRT8, -w0 + w1 - w2 + w3, -w0 * _SQRT8, -w0 - w1 - w2 - w3])
            pick = np.argmax(np.abs(leads), axis=0)
            c, s = _COS[pick], _SIN[pick]
            psi0[rotate], C[rotate], S[rotate] = _ROTATIONS[pick], c, s
            cc, ss = c * c, s * s
            q0[rotate] = c * (w0 * cc + w2 * ss) + s * (w1 * cc + w3 * ss)
            q1[rotate] = c * (w1 * (cc - 2 * ss) + 3 * w3 * ss) + s * (w2 * (2 * cc - ss) - 3 * w0 * cc)
            q2[rotate] = c * (w2 * (cc - 2 * ss) + 3 * w0 * ss) + s * (w1 * (ss - 2 * cc) + 3 * w3 * cc)
            q3[rotate] = c * (w3 * cc + w1 * ss) - s * (w0 * ss + w2 * cc)
        # Error of the coefficients: that of delta (slopes at most b + |d| + |h|) plus the rounding
        # of (9) and of the choice of psi0 (_coefficient_error).
        err = self._coefficient_error(delta2, delta3, delta_err)
        if rotate.size:  # a rotation mixes the four coefficients: sums of |its entries| <= 2 sqrt(2)
            terms = np.abs(w0) + np.abs(w1) + np.abs(w2) + np.abs(w3)
            err[rotate] = _SQRT8 * err[rotate] + (32.0 * _U) * terms
        t = _real_cubic_roots(q3, q2, q1, q0, False, True, 0.0, False, err)
        # Row by row (one root at a time): arrays of one block each stay small enough for
        # the allocator to reuse them, where (3, block) temporaries would be mapped afresh.
        psi = np.empty_like(t)
        r = np.empty_like(t)
        U = self.d * C + self.h * S
        V = self.h * C - self.d * S
        bC, bS = self.b * C, self.b * S
        for k in range(3):
            tk = t[k]
            # psi = psi0 + arctan(t), (cos psi, sin psi) = (C - S t, S + C t) / sqrt(1 + t^2), so
            # a2 = b cos psi = e2 / sqrt(w), a3 = d cos psi + h sin psi = e3 / sqrt(w), w = 1 + t^2.
            w = 1.0 + tk * tk
            e2 = bC - bS * tk
            e3 = U + V * tk
            s2, s3 = e2 * e2, e3 * e3
            # r from (7)-(8) in least squares, (a2 (a2^2 - d2) + a3 (a3^2 - d3)) / (2 (a2^2 + a3^2)).
            rk = (e2 * (s2 - w * delta2) + e3 * (s3 - w * delta3)) / (2.0 * np.sqrt(w) * (s2 + s3))
            pk = np.arctan(tk) + psi0
            # psi - pi is the same glide reflection with r of opposite sign.
            wrapped = pk >= np.pi / 2
            psi[k] = pk - np.pi * wrapped
            r[k] = rk - 2.0 * rk * wrapped
        return psi, r

    def direct_kinematics(self, rho_sq):
        r"""All real poses with the given squared leg lengths.

        The paper's method (Section II): the real roots of the cubic (9) give
        :math:`\psi`, equation (10) gives :math:`r`, equation (4) gives the two
        opposite values of :math:`g`.

        Parameters
        ----------
        rho_sq : array_like, shape (3,) or (..., 3)
            Squared leg lengths :math:`(\rho_1^2, \rho_2^2, \rho_3^2)`, nonnegative.

        Returns
        -------
        ndarray, shape (..., 6, 3)
            Poses :math:`(\psi, r, g)` with :math:`\psi \in [-\pi/2, \pi/2)`,
            real solutions first (ordered by :math:`\psi`, then by :math:`g`),
            rows of NaN where there are fewer than six. On :math:`S_2`
            (:math:`g = 0`) a solution appears twice.  The array is a (transposed) view
            of a buffer laid out solution by solution, for speed;
            ``np.ascontiguousarray`` gives a C-ordered copy if one is needed.

        Notes
        -----
        Exact near :math:`C`: the number of real roots of (9) is decided by the sign of a
        discriminant against its running error bound (:meth:`_psi_r_solutions`), with
        :math:`\delta_2, \delta_3` known to :math:`\varepsilon \max_i \rho_i^2` (the rounding
        that leg lengths computed from a pose carry; :math:`\varepsilon` the machine epsilon).
        So the solutions are exactly those of the given leg lengths, in number, at every joint
        point whose :math:`(\delta_2, \delta_3)` is farther from :math:`C` than
        :data:`EXACT_DISTANCE` :math:`\cdot\, \varepsilon\, (w_C + \max_i \rho_i^2)`,
        :math:`w_C` the larger side of the bounding box of :math:`C` (and :math:`g^2` not within
        rounding of 0: off :math:`S_2`). Closer to :math:`C` the sign is not trusted and a
        complex pair of roots of (9) is returned as a double root (the same pose twice, with
        each sign of :math:`g`): points inside :math:`C` keep all their solutions, points
        outside may get the four poses of that double root (:math:`\Sigma_1`) as their
        neighbours inside have them, never fewer solutions. A pose whose leg lengths were
        computed (with rounding) is thus found even on :math:`\Sigma_1`. On :math:`\Sigma_1` and
        :math:`\Sigma_2` at once, where such a root's :math:`r` is off by far more than
        rounding (to its square root, next to a double root) and
        :math:`g^2` by as much below 0, the pose is refined onto :math:`g = 0` on the legs
        (Gauss-Newton, :meth:`_onto_s2`) and kept where the legs are met to rounding.

        Examples
        --------
        The leg lengths of the goal pose of Section V: two real solutions, the goal
        :math:`(\pi/4, 1.1, 0.4)` and its mirror image :math:`g \mapsto -g`, then rows of NaN:

        >>> import numpy as np
        >>> from symmetric3rpr import Manipulator
        >>> m = Manipulator(1, 0, 1)
        >>> poses = m.direct_kinematics(m.leg_lengths_squared(np.pi / 4, 1.1, 0.4))
        >>> poses.shape
        (6, 3)
        >>> print(poses[:2].round(6))
        [[ 0.785398  1.1      -0.4     ]
         [ 0.785398  1.1       0.4     ]]
        >>> int(np.isnan(poses[:, 0]).sum())
        4

        Six real solutions at :math:`\rho^2 = (4, 3, 3)`, at :math:`\psi = \pi/12, \pi/4, 5\pi/12`,
        all with these leg lengths:

        >>> poses = m.direct_kinematics([4.0, 3.0, 3.0])
        >>> print((poses[:, 0] * 12 / np.pi).round(6))
        [1. 1. 3. 3. 5. 5.]
        >>> bool(np.allclose(m.leg_lengths_squared(*poses.T), [4.0, 3.0, 3.0]))
        True
        """
        rho_sq = last_axis("rho_sq", rho_sq, 3)
        if np.any(rho_sq < 0):
            raise ValueError("rho_sq must be nonnegative (squared leg lengths)")
        flat = rho_sq.reshape(-1, 3)
        # Filled as (solution, coordinate, point), so that every write is contiguous, and
        # returned as a (point, solution, coordinate) view of it.
        out = np.empty((6, 3, flat.shape[0]))
        # Vectorised over blocks of points: temporaries stay in cache.
        for start in range(0, flat.shape[0], _BLOCK):
            block = flat[start : start + _BLOCK]
            self._direct_kinematics_block(block, out[:, :, start : start + _BLOCK])
        return np.moveaxis(out, -1, 0).reshape(rho_sq.shape[:-1] + (6, 3))

    def _direct_kinematics_block(self, rho_sq, out):
        """Direct kinematics of an array (m, 3) of joint points, written into ``out`` (6, 3, m)."""
        rho_sq = rho_sq.T
        delta2 = (rho_sq[1] - rho_sq[0]) / 4.0
        delta3 = (rho_sq[2] - rho_sq[0]) / 4.0
        # delta carries the rounding of the leg lengths it is the difference of.
        # (the largest of the three rows, pairwise: a reduction over the strided axis is 7x slower)
        delta_err = np.finfo(float).eps * np.maximum(np.maximum(rho_sq[0], rho_sq[1]), rho_sq[2])
        psi, r = self._psi_r_solutions(delta2, delta3, delta_err)
        quarter = rho_sq[0] / 4.0
        # r is known to the rounding of the problem's lengths (the triangle's among them), so
        # r^2 to |r| times that: g^2 = rho1^2/4 - r^2 is 0 within 1e-12 of its terms and of |r| size
        size = self.b + abs(self.d) + abs(self.h)
        # Per root k: g^2 from (4), within rounding of 0 it is 0 (on Sigma_2: relative to its terms,
        # so that a change of unit changes nothing, issue 20); the key is
        # psi where g is real, +inf elsewhere (NaN psi: no real root k).
        keys, rs, g2s = [], [], []
        for k in range(3):
            rr = r[k] * r[k]
            g2 = quarter - rr
            terms = quarter + rr + np.abs(r[k]) * size
            real = g2 >= -1e-12 * terms
            # Just below, at a root within 1e-6 of another (a double root, on C, split by rounding
            # or not): its r is off by far more than rounding; a pose on S2 there (g = 0) is found
            # by refining (psi, r) on the legs (_onto_s2). Elsewhere the verdict is g^2's.
            near = np.flatnonzero(~real & (g2 >= -1e-6 * terms))
            if near.size:
                near = near[_has_partner(psi[:, near], k)]
            if near.size:
                on, p_on, r_on = self._onto_s2(rho_sq[:, near], psi[k][near], r[k][near])
                real[near[on]] = True
                psi[k][near[on]], r[k][near[on]], g2[near[on]] = p_on[on], r_on[on], 0.0
            keys.append(np.where(real, psi[k], np.inf))
            rs.append(r[k])
            g2s.append(np.maximum(g2, 0.0))
        # Real solutions first, by psi: a sorting network; r and g^2 follow the key.
        for i, j in ((0, 1), (1, 2), (0, 1)):
            swap = keys[j] < keys[i]
            keys[i], keys[j] = np.minimum(keys[i], keys[j]), np.maximum(keys[i], keys[j])
            for arr in (rs, g2s):
                arr[i], arr[j] = np.where(swap, arr[j], arr[i]), np.where(swap, arr[i], arr[j])
        for k in range(3):
            with np.errstate(invalid="ignore"):
                nan = keys[k] - keys[k]  # 0 where real, NaN where the key is +inf
            g = np.sqrt(g2s[k]) + nan
            for sign, row in ((-1.0, 2 * k), (1.0, 2 * k + 1)):
                np.add(keys[k], nan, out=out[row, 0])
                np.add(rs[k], nan, out=out[row, 1])
                np.multiply(g, sign, out=out[row, 2])

    def _onto_s2(self, rho_sq, psi, r, steps=8):
        r"""Poses :math:`(\psi, r, 0)` on :math:`\Sigma_2` with the legs ``rho_sq`` (3, n), refined from ``psi, r``.

        Gauss-Newton on the three equations (4)-(6) with :math:`g = 0` in the two unknowns
        (their 3 x 2 jacobian keeps its rank on :math:`\Sigma_1` too), at most ``steps`` steps.
        Returns ``(on, psi, r)``: ``on`` where the legs are met to their rounding
        (:math:`64\varepsilon \max_i \rho_i^2`), that is where the joint point is on :math:`S_2`
        to rounding; elsewhere there is no such pose and the caller keeps its verdict.
        """
        psi, r = psi.astype(float), r.astype(float)
        top = np.max(rho_sq, axis=0)
        for _ in range(steps):
            a2, a3 = self._axis_offsets(psi)
            da2, da3 = -self.b * np.sin(psi), -self.d * np.sin(psi) + self.h * np.cos(psi)
            e = np.stack([-r, a2 - r, a3 - r])
            f = 4.0 * e * e - rho_sq
            jp = 8.0 * e * np.stack([np.zeros_like(psi), da2, da3])
            jr = -8.0 * e
            # normal equations of the 3 x 2 least squares, solved by Cramer's rule
            app, apr, arr = np.sum(jp * jp, 0), np.sum(jp * jr, 0), np.sum(jr * jr, 0)
            bp, br = np.sum(jp * f, 0), np.sum(jr * f, 0)
            det = app * arr - apr * apr
            with np.errstate(divide="ignore", invalid="ignore"):
                dp, dr = (arr * bp - apr * br) / det, (app * br - apr * bp) / det
            ok = np.isfinite(dp) & np.isfinite(dr)
            psi, r = np.where(ok, psi - dp, psi), np.where(ok, r - dr, r)
        a2, a3 = self._axis_offsets(psi)
        residual = np.max(np.abs(4.0 * np.stack([-r, a2 - r, a3 - r]) ** 2 - rho_sq), axis=0)
        on = residual <= 64.0 * np.finfo(float).eps * top
        # psi -+ pi is the same pose with r of opposite sign (g = 0): back into [-pi/2, pi/2)
        turn = np.where(psi >= np.pi / 2, -np.pi, np.where(psi < -np.pi / 2, np.pi, 0.0))
        return on, psi + turn, np.where(turn == 0.0, r, -r)

    # ------------------------------------------------------------------------------------
    # Delegations for readers: a plain method each, calling the function of a later section.
    # m.cusp_angles() reads like the paper; inside the package the modules call the module
    # functions (cusp_angles(m)), never these methods. Each imports its module when called,
    # since that module sits above this one in the layers (the one function-level import that
    # tools/check_structure.py allows, and only between these two comment lines).
    # ------------------------------------------------------------------------------------
    def jacobian_determinant(self, psi, r, g):
        r"""Jacobian determinant :math:`512\,bh\,g\,(r_\Gamma(\psi) - r)`.

        See :func:`symmetric3rpr.singularities.jacobian_determinant`.
        """
        from .singularities import jacobian_determinant

        return jacobian_determinant(self, psi, r, g)

    def aspect(self, psi, r, g):
        r"""Aspect (+1 or -1) of a pose, ValueError if singular.

        See :func:`symmetric3rpr.singularities.aspect`.

        Examples
        --------
        >>> m = Manipulator(1, 0, 1)
        >>> m.aspect(np.pi / 4, 1.1, 0.4), m.aspect(np.pi / 4, 1.1, -0.4)  # the goal of Section V
        (-1, 1)
        """
        from .singularities import aspect

        return aspect(self, psi, r, g)

    def critical_r(self, psi):
        r"""The jacobian curve :math:`\Gamma`, equation (11).

        See :func:`symmetric3rpr.singularities.critical_r`.
        """
        from .singularities import critical_r

        return critical_r(self, psi)

    def deltoid(self, n=301):
        r"""Points (n, 2) of the curve :math:`C`, parameterisation (12).

        See :func:`symmetric3rpr.singularities.deltoid`.
        """
        from .singularities import deltoid

        return deltoid(self, n)

    def cusp_angles(self):
        r"""The three :math:`\psi_\mathrm{cusp}` of equation (14).

        See :func:`symmetric3rpr.singularities.cusp_angles`.

        Examples
        --------
        The paper's example: :math:`-5\pi/12, -\pi/12, \pi/4` (Section III-C).

        >>> print((Manipulator(1, 0, 1).cusp_angles() * 12 / np.pi).round(6))
        [-5. -1.  3.]
        """
        from .singularities import cusp_angles

        return cusp_angles(self)

    def bifurcation_values(self):
        r""":math:`(\beta_1, \beta_2, \beta_3)` of Section IV.

        See :func:`symmetric3rpr.cusps.bifurcation_values`.

        Examples
        --------
        The paper's example: :math:`1/8, 1/8, 2` (Section IV).

        >>> print(Manipulator(1, 0, 1).bifurcation_values().round(6))
        [0.125 0.125 2.   ]
        """
        from .cusps import bifurcation_values

        return bifurcation_values(self)

    def cusp_count(self, rho1_sq):
        r"""Number of cusps in the slice :math:`\rho_1^2 = c` (Section IV).

        See :func:`symmetric3rpr.cusps.cusp_count`.

        Examples
        --------
        Below :math:`\beta_1 = 1/8`, between :math:`\beta_2 = 1/8` and :math:`\beta_3 = 2`, above
        :math:`\beta_3` (the paper's example):

        >>> m = Manipulator(1, 0, 1)
        >>> m.cusp_count(0.1), m.cusp_count(1.0), m.cusp_count(4.0)
        (0, 2, 3)
        """
        from .cusps import cusp_count

        return cusp_count(self, rho1_sq)

    def assembly_mode_label(self, psi, r, g):
        r"""Label 0-3 of a pose (Section V).

        See :func:`symmetric3rpr.assembly_modes.assembly_mode_label`.

        Examples
        --------
        The goal of Section V is labelled 0 (outside :math:`C`):

        >>> Manipulator(1, 0, 1).assembly_mode_label(np.pi / 4, 1.1, 0.4)
        0
        """
        from .assembly_modes import assembly_mode_label

        return assembly_mode_label(self, psi, r, g)

    def characteristic_r(self, psi):
        r"""The characteristic curves :math:`c_\pm` (Section V).

        See :func:`symmetric3rpr.assembly_modes.characteristic_r`.
        """
        from .assembly_modes import characteristic_r

        return characteristic_r(self, psi)

    # ------------------------------------------------------------ end of the delegations
