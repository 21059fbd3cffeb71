r"""A joint-space path verified on its segments, not only at its samples (issue 20).

A plan is a polyline in the joint space :math:`(\rho_1^2, \rho_2^2, \rho_3^2)` with a pose at each
sample. Between two samples the manipulator moves along the straight joint segment, and its pose is
the continuation of the pose at the first sample. :func:`verify_segments` follows that continuation
along every segment in sub-steps, by Newton's method on the leg lengths (4)-(6) in
:math:`(\psi, r, g)` (an algorithm independent of the planner's, which continues
:math:`(\psi, r)` on :math:`\Phi` of (7)-(8)); its linear solves take rows 2 and 3 less row 1
(free of g, linear in r), which keeps them as well conditioned as the pose itself far out in r,
where the plain jacobian's columns of r and g are nearly parallel. It checks at each sub-step that

* the pose exists (Newton's method converges to the joint point, to rounding),
* :math:`\det J = 512\,bh\,g\,(r_\Gamma(\psi) - r)` (Section III) keeps its sign,
* each factor of :math:`\det J`, :math:`g` and :math:`r_\Gamma(\psi) - r`, keeps its sign and
  changes by at most half its smaller value at the two ends of the sub-step (so neither can
  vanish in between unless the pose turns within the sub-step, which the next check excludes),
* Newton's correction is small against the move (the corrector stays on the predictor's
  branch: no jump to another solution), up to the pose's own rounding (the legs' rounding
  through the inverse jacobian),
* that rounding, carried to the two factors, is at most half of each (:func:`pose_resolution`;
  next to a singularity far out in r the legs no longer decide the factors' signs: the segment
  fails rather than being passed on numbers that cannot decide it),

and at the end of each segment that the continued pose is the next sample's pose. Each segment
has its own sub-step: the whole segment at first, 1.5 times longer after an accepted one,
halved after a refused one; a segment whose sub-step falls below 1e-14 of it (rounding), or that
is not done after :data:`MAX_SUBSTEPS` rounds, fails. Changes of a factor below its rounding
(1e-12 of its terms) are not counted.
All segments are followed together (vectorised over the segments). :math:`\min |\det J|` over
the sub-steps is the minimum along the path that a plan reports.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._validation import last_axis, positive_scalar, takes_manipulator
from .singularities import critical_r_unchecked

__all__ = ["SegmentCheck", "verify_segments", "pose_resolution", "MAX_SUBSTEPS", "RESOLVED"]

MAX_SUBSTEPS = 10**5
"""The most rounds of sub-steps; a segment not followed to its end within them fails."""

RESOLVED = 0.5
"""The largest :func:`pose_resolution` at which a sub-step is accepted."""

_NEWTON = 8  # Newton iterations per sub-step
_FIRST = 1  # the first sub-step is the whole segment; then x 1.5 when accepted, / 2 when not
_DS_FLOOR = 1e-14  # a sub-step shorter than this fraction of its segment fails it (rounding)
_ROUNDING = 4 * np.finfo(float).eps  # the legs' squares, computed, to about this fraction of their size
_LESS_ROW_1 = np.array([[1.0, 0.0, 0.0], [-1.0, 1.0, 0.0], [-1.0, 0.0, 1.0]])  # rows 2, 3 less row 1


@dataclass(frozen=True)
class SegmentCheck:
    r"""What :func:`verify_segments` found, for the M = N - 1 segments of N samples.

    Attributes
    ----------
    ok : ndarray of bool, shape (M,)
        Whether each segment passed.
    min_abs_det : ndarray, shape (M,)
        :math:`\min |\det J|` over the sub-steps of each segment (its ends included); NaN where it failed.
    substeps : ndarray of int, shape (M,)
        The sub-steps accepted on each segment.
    """

    ok: np.ndarray
    min_abs_det: np.ndarray
    substeps: np.ndarray

    @property
    def all_ok(self):
        """Whether every segment passed."""
        return bool(np.all(self.ok))

    @property
    def failed(self):
        """Indices of the segments that failed."""
        return np.flatnonzero(~self.ok)


def _newton_system(m, pose, target):
    r"""The equations legs = target for Newton's method, with rows 2 and 3 less row 1.

    The same equations (4)-(6): with :math:`a_1 = 0`, :math:`\rho_i^2 - \rho_1^2 = 4 a_i (a_i - 2r)`
    is free of g and linear in r. Far out in r the three legs nearly agree and the columns of r and
    g in the plain jacobian are nearly parallel (condition 1e9 and more on thin triangles, so that a
    solve loses most digits); the reduced rows keep the solve as well conditioned as the pose is.

    Returns
    -------
    residual : ndarray, shape (n, 3)
        ``legs - target``, the plain residual (its size is what the tolerance bounds).
    reduced : ndarray, shape (n, 3)
        The residual of the reduced rows.
    jac : ndarray, shape (n, 3, 3)
        Their jacobian in (psi, r, g).
    """
    # written into arrays made once (the loops of _sub_step and _ends_match call it 10 times and more
    # per plan: the allocations of stacks and concatenations cost more than the arithmetic)
    n = len(pose)
    psi, r, g = pose[:, 0], pose[:, 1], pose[:, 2]
    c, s = np.cos(psi), np.sin(psi)
    a, da = np.empty((n, 2)), np.empty((n, 2))
    a[:, 0], a[:, 1] = m.b * c, m.d * c + m.h * s
    da[:, 0], da[:, 1] = -m.b * s, -m.d * s + m.h * c
    rc = r[:, None]
    differences = 4.0 * a * (a - 2.0 * rc)
    residual = np.empty((n, 3))
    residual[:, 0] = 4.0 * (r * r + g * g)
    np.add(residual[:, :1], differences, out=residual[:, 1:])
    residual -= target
    reduced = np.empty((n, 3))
    reduced[:, 0] = residual[:, 0]
    np.subtract(differences, target[:, 1:] - target[:, :1], out=reduced[:, 1:])
    jac = np.zeros((n, 3, 3))
    jac[:, 0, 1], jac[:, 0, 2] = 8.0 * r, 8.0 * g
    jac[:, 1:, 0] = 8.0 * da * (a - rc)
    jac[:, 1:, 1] = -8.0 * a
    return residual, reduced, jac


def _distance(m, poses):
    """min(|g|, |r - r_Gamma(psi)|): how far a pose is from Sigma_2 and Sigma_1 (in g and r)."""
    return np.minimum(np.abs(poses[:, 2]), np.abs(poses[:, 1] - critical_r_unchecked(m, poses[:, 0])))


def _factors(m, poses, r_gamma=None):
    """The two factors g and r_Gamma(psi) - r of det J (Section III), shape (n, 2); ``r_gamma`` is
    r_Gamma(psi) if the caller has it."""
    r_gamma = critical_r_unchecked(m, poses[:, 0]) if r_gamma is None else r_gamma
    return np.stack([poses[:, 2], r_gamma - poses[:, 1]], axis=-1)


def _usable(jac):
    """Which jacobians (n, 3, 3) are finite and invertible; the others are set to the identity
    in place, so that a stacked solve runs (its rows are then ignored).

    Invertible means what ``np.linalg.det`` (LU with partial pivoting) says: its determinant is
    finite and not 0. It is asked only where :func:`_clearly_invertible` cannot say yes alone.
    """
    finite = np.all(np.isfinite(jac), axis=(1, 2))
    if not finite.all():
        jac[~finite] = np.eye(3)
    good = finite & _clearly_invertible(jac)
    unsure = np.flatnonzero(finite & ~good)
    if len(unsure):
        with np.errstate(all="ignore"):  # subnormal entries (psi about 1e-311): det 0 or not finite
            det = np.linalg.det(jac[unsure])
        good[unsure] = np.isfinite(det) & (np.abs(det) > 0)
    if not good.all():
        jac[~good] = np.eye(3)
    return good


def _clearly_invertible(jac):
    r"""Finite jacobians (n, 3, 3) for which ``np.linalg.det`` is surely finite and not 0, unasked.

    With :math:`M` the largest entry of a matrix in :math:`[10^{-80}, 10^{80}]` and its cofactor
    determinant :math:`|D| > 10^{-10} M^3`: LU with partial pivoting computes the exact factors of
    :math:`A + E`, :math:`|E| \le \gamma_3 |L||U| \le 12 \gamma_3 M` (growth at most 4), which moves the
    determinant by less than :math:`10^{-13} M^3`, and :math:`D` is computed to :math:`10^{-14} M^3`; so
    the product of the pivots is within 0.1 % of :math:`D`, between :math:`10^{-250}` and
    :math:`10^{241}`: finite and not 0 (tests/test_segments.py compares the two verdicts).
    """
    with np.errstate(all="ignore"):
        big = np.max(np.abs(jac), axis=(1, 2))
        a, b, c = jac[:, 0, 0], jac[:, 0, 1], jac[:, 0, 2]
        d, e, f = jac[:, 1, 0], jac[:, 1, 1], jac[:, 1, 2]
        g, h, k = jac[:, 2, 0], jac[:, 2, 1], jac[:, 2, 2]
        det = a * (e * k - f * h) - b * (d * k - f * g) + c * (d * h - e * g)
        return (big >= 1e-80) & (big <= 1e80) & (np.abs(det) > 1e-10 * big * big * big)


def _plain_inverse(jac, good=None):
    """The plain jacobian's inverse (d pose / d legs) from the reduced rows' jacobians, shape (n, 3, 3);
    infinite where a jacobian is not finite and invertible. With ``good``, ``jac`` is already made
    usable (:func:`_usable`, which returned ``good``)."""
    if good is None:
        jac = jac.copy()
        good = _usable(jac)
    with np.errstate(all="ignore"):
        inverse = np.linalg.inv(jac) @ _LESS_ROW_1
    inverse[~good] = np.inf
    return inverse


def _spread(inverse, scale):
    """How far a pose moves (psi times scale, r, g) per unit change of the legs' squares: the largest
    row sum of the plain jacobian's inverse (:func:`_plain_inverse`; infinite where it has none)."""
    with np.errstate(all="ignore"):
        spread = np.max(np.sum(np.abs(inverse * np.array([scale, 1.0, 1.0])[:, None]), axis=2), axis=1)
    return np.where(np.isnan(spread), np.inf, spread)


def _critical_r_slope(m, psi):
    """d r_Gamma / d psi, from (11): r_Gamma = (A c^2 s + B c^3 + C c) / h."""
    c, s = np.cos(psi), np.sin(psi)
    a, b = m.h * m.h + m.b * m.d - m.d * m.d, (2 * m.d - m.b) * m.h
    return (a * c * (c * c - 2 * s * s) - 3 * b * c * c * s - (m.b - m.d) * m.h * s) / m.h


def _unresolved(m, poses, inverse, legs_size, factors=None):
    """The legs' rounding carried to the two factors g and r_Gamma(psi) - r of det J through the
    plain jacobian's inverse (:func:`_plain_inverse`), over the factors (``factors``, if the caller
    has them): the larger ratio."""
    slope = _critical_r_slope(m, poses[:, 0])
    with np.errstate(all="ignore"):  # a nearly singular pose: an infinite ratio, not resolved
        noise_g = np.sum(np.abs(inverse[:, 2]), axis=1)
        noise_d = np.sum(np.abs(slope[:, None] * inverse[:, 0] - inverse[:, 1]), axis=1)
        factors = np.abs(_factors(m, poses) if factors is None else factors)
        ratio = np.maximum(noise_g / factors[:, 0], noise_d / factors[:, 1]) * (_ROUNDING * legs_size)
    return np.where(np.isnan(ratio), np.inf, ratio)


def _sub_step(m, pose, target, scale, tol):
    """One predictor-corrector sub-step for each row: the new poses, whether each is accepted, and
    det J at the new poses (as :func:`_det`)."""
    _, reduced, jac = _newton_system(m, pose, target)
    ok = _usable(jac)
    predicted = pose - np.linalg.solve(jac, reduced[..., None])[..., 0]
    new = predicted.copy()
    for _ in range(_NEWTON):
        residual, reduced, jac = _newton_system(m, new, target)
        res = np.max(np.abs(residual), axis=1)
        if np.all(res <= tol):
            break
        good = _usable(jac)
        ok &= good
        new = new - np.linalg.solve(jac, _zero_where_not(good, reduced)[..., None])[..., 0]
    else:
        residual, _, _ = _newton_system(m, new, target)
        res = np.max(np.abs(residual), axis=1)
    ok &= res <= tol
    wild = ~np.all(np.isfinite(new) & (np.abs(new) < 1e50), axis=1)  # Newton diverged
    new[wild], predicted[wild] = pose[wild], pose[wild]
    ok &= ~wild
    move = np.max(np.abs(new - pose) * [scale, 1.0, 1.0], axis=1)
    drift = np.max(np.abs(new - predicted) * [scale, 1.0, 1.0], axis=1)
    # the pose is only as exact as the legs' rounding through the inverse jacobian (next to a
    # singularity far out in r, 1e-5 of g and more): a drift within that is not a jump
    inverse, size = _plain_inverse(jac), np.max(np.abs(target), axis=1)
    blur = _spread(inverse, scale) * _ROUNDING * size
    ok &= drift <= 0.25 * move + 1e-12 * scale + blur
    r_gamma = critical_r_unchecked(m, new[:, 0])
    f0, f1 = _factors(m, pose), _factors(m, new, r_gamma)
    # rounding of the factors: of g, and of r_Gamma(psi) - r (large terms on thin triangles)
    noise = 1e-12 * np.stack(
        [np.abs(new[:, 2]) + scale, np.abs(new[:, 1]) + np.abs(r_gamma) + scale], axis=-1
    )
    same = (np.sign(f0) == np.sign(f1)) & (np.minimum(np.abs(f0), np.abs(f1)) > noise)
    ok &= _unresolved(m, new, inverse, size, f1) <= RESOLVED  # the legs decide the factors
    ok &= np.all(same & (np.abs(f1 - f0) <= 0.5 * np.minimum(np.abs(f0), np.abs(f1)) + noise), axis=1)
    return new, ok, 512.0 * m.b * m.h * new[:, 2] * f1[:, 1]  # _det(m, new), its factors reused


def _zero_where_not(good, values):
    """``np.where(good[:, None], values, 0.0)``: ``values`` itself where every row is good."""
    return values if good.all() else np.where(good[:, None], values, 0.0)


def _follow(m, rho_sq, poses, scale):
    """Follow every segment with its own adaptive sub-step: (ok, min |det J|, sub-steps) per segment."""
    a, b = rho_sq[:-1], rho_sq[1:]
    n = len(a)
    pose = poses[:-1].copy()
    tol = 1e-11 * np.maximum(np.max(np.abs(a), axis=1), np.max(np.abs(b), axis=1)) + 1e-300
    s, ds = np.zeros(n), np.full(n, 1.0 / _FIRST)
    det = np.abs(_det(m, pose))
    steps = np.zeros(n, dtype=int)
    active, failed = np.ones(n, dtype=bool), np.zeros(n, dtype=bool)
    for _ in range(MAX_SUBSTEPS):
        idx = np.flatnonzero(active)
        if not len(idx):
            break
        t = np.minimum(s[idx] + ds[idx], 1.0)
        target = np.where((t >= 1.0)[:, None], b[idx], a[idx] + t[:, None] * (b[idx] - a[idx]))
        new, good, det_new = _sub_step(m, pose[idx], target, scale, tol[idx])
        acc, rej = idx[good], idx[~good]
        pose[acc], s[acc] = new[good], t[good]
        det[acc] = np.minimum(det[acc], np.abs(det_new[good]))
        steps[acc] += 1
        ds[acc] *= 1.5
        ds[rej] *= 0.5
        failed[rej[ds[rej] < _DS_FLOOR]] = True
        active = ~failed & (s < 1.0)
    else:
        failed |= s < 1.0
    ok = ~failed & _ends_match(m, pose, b, poses[1:], scale)
    ok &= np.sign(_det(m, pose)) == np.sign(_det(m, poses[:1]))[0]
    return ok, det, steps


def _ends_match(m, pose, target, sample, scale):
    """Whether the continued poses at the segments' ends are the next samples' poses.

    The continued pose meets its joint point only to the sub-steps' tolerance (1e-11 of the legs),
    which next to a singularity (a narrow passage inside a stroke) moves the pose by that times
    the inverse jacobian: a few Newton steps first bring it to rounding. It must then be within
    1e-7 of the problem's size of the sample, or within ten times its residual through the
    inverse jacobian (the pose's own conditioning).
    """
    end = pose.copy()
    for _ in range(_NEWTON):
        _, reduced, jac = _newton_system(m, end, target)
        step = np.linalg.solve(jac, _zero_where_not(_usable(jac), reduced)[..., None])[..., 0]
        finite = np.all(np.isfinite(step), axis=1)
        end = end - step if finite.all() else np.where(finite[:, None], end - step, end)
    plain, _, jac = _newton_system(m, end, target)
    good = _usable(jac)
    spread = _spread(_plain_inverse(jac, good), scale)  # infinite where jac is not usable
    residual = np.maximum(np.max(np.abs(plain), axis=1), _ROUNDING * np.max(np.abs(target), axis=1))
    close = np.max(np.abs(end - sample) * [scale, 1.0, 1.0], axis=1)
    size = scale + np.max(np.abs(sample[:, 1:]), axis=1)
    moved = np.max(np.abs(end - pose) * [scale, 1.0, 1.0], axis=1)
    return good & (moved <= 1e-3 * size) & (close <= np.maximum(1e-7 * size, 10.0 * spread * residual))


def _det(m, poses):
    return 512.0 * m.b * m.h * poses[:, 2] * (critical_r_unchecked(m, poses[:, 0]) - poses[:, 1])


@takes_manipulator
def pose_resolution(m, poses):
    r"""How finely the legs fix each pose in double precision, against its distance to a singularity.

    The legs' squares (4)-(6) are computed to about 4 machine epsilons of their size. Through the
    inverse jacobian that moves each factor of :math:`\det J` (Section III), :math:`g` and
    :math:`r_\Gamma(\psi) - r`, by up to the row sum of :math:`|\nabla f\, J^{-1}|` times it;
    the larger ratio of that to the factor says whether the legs can decide the pose's side of
    :math:`\Sigma_2` and :math:`\Sigma_1`. :func:`verify_segments` refuses a sub-step that ends
    at a pose above :data:`RESOLVED` (so a segment through such poses fails), and
    :func:`~symmetric3rpr.planning.plan_path` a start or goal above it. The ratio grows next to
    the singular surfaces (as 1 / distance squared) and far out in r on thin triangles, where
    :math:`g^2` is lost against :math:`r^2` in the legs (r about 1e5 at h = 1e-6). It is first
    order in the rounding: the tests compare it with exact solves of the rounded legs, within 5 %
    away from the singular surfaces and within a factor 2 next to them (1e-7 from
    :math:`\Sigma_1`), where the legs' second order is of the rounding's size.

    Parameters
    ----------
    m : Manipulator
    poses : array_like, shape (..., 3)
        Poses :math:`(\psi, r, g)`.

    Returns
    -------
    ndarray, shape (...)
        The ratio (``inf`` on a singular pose).
    """
    poses = last_axis("poses", poses, 3)
    flat = poses.reshape(-1, 3)
    legs = m.leg_lengths_squared(flat[:, 0], flat[:, 1], flat[:, 2])
    _, _, jac = _newton_system(m, flat, legs)
    return _unresolved(m, flat, _plain_inverse(jac), np.max(np.abs(legs), axis=1)).reshape(poses.shape[:-1])


@takes_manipulator
def verify_segments(m, rho_sq, poses, *, scale=None):
    r"""Follow a joint-space polyline from pose to pose, in sub-steps, and check every segment.

    Parameters
    ----------
    m : Manipulator
    rho_sq : array_like, shape (N, 3)
        The samples :math:`(\rho_1^2, \rho_2^2, \rho_3^2)`; the path is the polyline through them.
    poses : array_like, shape (N, 3)
        The pose :math:`(\psi, r, g)` at each sample (:math:`\psi` unwrapped), in one aspect.
    scale : float, optional
        The length that converts a change of :math:`\psi` into one of :math:`r` (default:
        :math:`\max(b, |d|, |h|)`).

    Returns
    -------
    SegmentCheck
        Per segment: passed or not, :math:`\min|\det J|` over its sub-steps, the sub-steps used.
        See the module docstring for what is checked.
    """
    rho_sq = last_axis("rho_sq", rho_sq, 3).reshape(-1, 3)
    poses = last_axis("poses", poses, 3).reshape(-1, 3)
    if rho_sq.shape != poses.shape:
        raise ValueError(
            f"rho_sq and poses must have the same shape (N, 3), got {rho_sq.shape} and {poses.shape}"
        )
    if len(rho_sq) < 1:
        raise ValueError("rho_sq and poses must hold at least one sample (N >= 1), got none")
    scale = float(m.size) if scale is None else positive_scalar("scale", scale)
    ok, det, steps = _follow(m, rho_sq, poses, scale)
    return SegmentCheck(ok=ok, min_abs_det=np.where(ok, det, np.nan), substeps=steps)
