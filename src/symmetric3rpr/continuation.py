r"""Continuation of a pose along a path of the :math:`(\delta_2, \delta_3)` plane (Sections II and V).

At a fixed :math:`\nu` the pose's :math:`(\psi, r)` along a path in the
:math:`(\delta_2, \delta_3)` plane does not depend on :math:`\nu`: it solves
:math:`\Phi(\psi, r) = (\delta_2, \delta_3)` (equations (7)-(8)), and
:math:`g^2 = (\nu - 4(\delta_2 + \delta_3))/12 - r^2`. :func:`continue_poses` follows a
solution along a polyline by Newton's method on :math:`\Phi` (and its jacobian, whose
determinant :math:`4bh\,(r_\Gamma(\psi) - r)` tells the side of :math:`\Gamma`) in small steps that never cross :math:`\Gamma`; :func:`lift` samples the moves along
:math:`(1, 1, 1)` at fixed :math:`(\psi, r)`. The planner (:mod:`symmetric3rpr.planning`) and
the loops about a cusp (:mod:`symmetric3rpr.loops`) share them. A continuation that cannot go on
raises a :class:`ContinuationError`: :class:`Stalled`, :class:`TooManySamples` or
:class:`LevelTooLow`, which the callers turn into a ValueError naming their own parameter.
"""

from __future__ import annotations

import math

import numpy as np

from ._validation import finite_scalar, flag, last_axis, positive_scalar, takes_manipulator
from .coordinates import g_squared_from_nu_unchecked

__all__ = [
    "MAX_SAMPLES",
    "ContinuationError",
    "LevelTooLow",
    "Stalled",
    "TooManySamples",
    "continue_poses",
    "lift",
]

MAX_SAMPLES = 10**6
"""The most samples a continuation (and so a plan) may have. :func:`continue_poses` raises
:class:`TooManySamples` beyond it; :func:`symmetric3rpr.planning.plan_path` refuses a ``max_step``,
``nu`` or ``margin`` that would need more, with a ValueError naming it."""


_FIRST_STEP = 0.01  # the first step of each segment, as a fraction of it (see carry_step)


class ContinuationError(ValueError):
    """A continuation could not be carried out (a ValueError: the inputs allow no continuation).

    The planner and the loops catch the subclasses and say why in their own terms."""


class LevelTooLow(ContinuationError):
    r""":math:`g^2 \le 0` on the way at the working level ``nu``: the level must be raised."""


class Stalled(ContinuationError):
    """The continuation could not go on: a step would be shorter than rounding (the path meets a
    singularity, to rounding)."""


class TooManySamples(ContinuationError):
    """The continuation needs more than :data:`MAX_SAMPLES` samples."""


def _stepper(m):
    r"""One Newton step on :math:`\Phi(\psi, r) = (t_2, t_3)` (equations (7)-(8)) for the geometry ``m``.

    Unchecked scalar arithmetic with the geometry's numbers bound once, for the inner loop of
    :func:`continue_poses` (private: nothing else calls it).

    Parameters
    ----------
    m : Manipulator

    Returns
    -------
    callable
        ``step(psi, r, t2, t3) -> (du, dv, residual, det)``: at the pose ``(psi, r)`` and the
        target :math:`(\delta_2, \delta_3) = (t_2, t_3)`, the correction ``(du, dv)`` of
        :math:`(\psi, r)` (0 on :math:`\Gamma`, ``det == 0``); the residual
        :math:`\max |(t_2, t_3) - \Phi(\psi, r)|` less what the rounding of Phi's terms
        :math:`a_i^2` and :math:`2a_ir` and that of :math:`\psi` explains (they may be much
        larger than Phi itself, on thin triangles, where :math:`r` is large, or far from the
        origin): at most 0 means converged to rounding; and the jacobian determinant
        :math:`j_{11}j_{22} - j_{12}j_{21} = 4bh\,(r_\Gamma(\psi) - r)` of :math:`\Phi`, which
        tells the side of :math:`\Gamma` (equation (11)). The jacobian is
        :math:`\partial(\delta_2, \delta_3)/\partial(\psi, r)`, with :math:`a_2 = b\cos\psi`,
        :math:`a_3 = d\cos\psi + h\sin\psi` and :math:`\delta_i = a_i^2 - 2a_ir`.
    """
    frame, solve = _frames(m)
    return lambda psi, r, t2, t3: solve(frame(psi, r), t2, t3)


def _frames(m):
    r""":func:`_stepper`'s step in two parts: what depends on the pose only, and the rest.

    ``frame(psi, r)`` is :math:`\Phi(\psi, r)`, the jacobian and its determinant, and the rounding
    allowance of the residual at the pose; ``solve(frame, t2, t3)`` the step's
    ``(du, dv, residual, det)`` to the target. :func:`continue_poses` keeps the frame of the
    corrector's last iterate, which is the next sample, for the next predictor (the same floats as
    calling the step again there, which would compute them again).
    """
    b, d, h = float(m.b), float(m.d), float(m.h)
    cos, sin = math.cos, math.sin

    def frame(psi, r):
        c, s = cos(psi), sin(psi)
        a2, a3 = b * c, d * c + h * s
        j11, j12 = 2 * (-b * s) * (a2 - r), -2 * a2
        j21, j22 = 2 * (-d * s + h * c) * (a3 - r), -2 * a3
        noise = (
            j12 * j12
            + j22 * j22
            + 2.0 * (abs(j12) + abs(j22)) * abs(r)
            + (1.0 + abs(psi)) * (abs(j11) + abs(j21))
        )
        phi2, phi3 = a2 * a2 - 2 * a2 * r, a3 * a3 - 2 * a3 * r
        return phi2, phi3, j11, j12, j21, j22, 8e-16 * noise, j11 * j22 - j12 * j21

    def solve(f, t2, t3):
        phi2, phi3, j11, j12, j21, j22, slack, det = f
        e2, e3 = t2 - phi2, t3 - phi3
        res = max(abs(e2), abs(e3)) - slack
        if det == 0:  # on Gamma: no correction (the caller sees det = 0 and shortens its step)
            return 0.0, 0.0, res, 0.0
        return (j22 * e2 - j12 * e3) / det, (j11 * e3 - j21 * e2) / det, res, det

    return frame, solve


def _newton_step(m, psi, r, t2, t3):
    """One Newton step of :func:`_stepper` for ``m``: ``(du, dv, residual, det)`` (the tests' entry point)."""
    return _stepper(m)(psi, r, t2, t3)


def _check_inputs(m, waypoints, psi, r, max_step, scale, nu, rho1_sq):
    r"""The checked inputs of :func:`continue_poses`, and ``g^2`` as a function of
    :math:`(\delta_2 + \delta_3, r)` at the level ``nu`` or in the slice ``rho1_sq`` (None if neither)
    with where that is: ``(function, words, name, value)``."""
    waypoints = last_axis("waypoints", waypoints, 2)
    if waypoints.ndim != 2 or len(waypoints) < 1:
        raise ValueError(f"waypoints must have shape (K, 2) with K >= 1, got shape {waypoints.shape}")
    psi, r = finite_scalar("psi", psi), finite_scalar("r", r)
    max_step, scale = positive_scalar("max_step", max_step), positive_scalar("scale", scale)
    if nu is not None and rho1_sq is not None:
        raise ValueError("give nu or rho1_sq, not both: g is bounded at one level or in one slice")
    g_squared = None
    if nu is not None:
        nu = finite_scalar("nu", nu)
        g_squared = (lambda dsum, r: g_squared_from_nu_unchecked(nu, dsum, r), "at level", "nu", nu)
    elif rho1_sq is not None:
        c = positive_scalar("rho1_sq", rho1_sq)
        g_squared = (lambda dsum, r: 0.25 * c - r * r, "in the slice", "rho1_sq", c)  # (4)
    res = _newton_step(m, psi, r, float(waypoints[0, 0]), float(waypoints[0, 1]))[2]
    if not res <= 1e-6 * ((m.b + abs(m.d) + abs(m.h)) ** 2 + float(np.max(np.abs(waypoints)))):
        raise ValueError(
            f"(psi, r) = ({psi:g}, {r:g}) must solve Phi(psi, r) = waypoints[0] (equations (7)-(8)), "
            f"off by {res:.3g}"
        )
    return waypoints, psi, r, max_step, scale, g_squared


@takes_manipulator
def continue_poses(m, waypoints, psi, r, max_step, scale, nu=None, *, rho1_sq=None, carry_step=False):
    r"""Continue :math:`(\psi, r)` along the polyline ``waypoints`` by Newton's method on :math:`\Phi`.

    Each step changes :math:`r` (and :math:`g` at level ``nu``, or in the slice ``rho1_sq``, if given) by at most
    ``max_step`` and :math:`\psi` by at most ``max_step / scale``. A step is halved if Newton's
    method does not converge, if its correction is not small against the step (a jump to
    another solution), or if the pose changes side of :math:`\Gamma` (the sign of the jacobian
    determinant of :math:`\Phi`); it grows by half after a success (see ``carry_step``). A step
    whose predicted move is too large to be kept is refused before it is corrected. Every corner of
    the polyline is a sample, and the steps are bounded (:data:`MAX_SAMPLES`, and a least step of
    the rounding of the segment).

    Parameters
    ----------
    m : Manipulator
    waypoints : array_like, shape (K, 2)
        Corners (:math:`K \ge 1`) in the :math:`(\delta_2, \delta_3)` plane; the first is :math:`\Phi(\psi, r)`.
    psi, r : float
        The start, a solution of :math:`\Phi(\psi, r) =` ``waypoints[0]`` off :math:`\Gamma`.
    max_step : float
        Positive: the largest change of :math:`r` (and :math:`g`) between samples.
    scale : float
        Positive length scale: :math:`\psi` changes by at most ``max_step / scale``
        (:func:`symmetric3rpr.planning.plan_scale`).
    nu : float, optional
        A level :math:`\nu` at which :math:`g` is bounded per step too.
    rho1_sq : float, optional
        Or a slice :math:`\rho_1^2 = c > 0` in which it is: :math:`g^2 = c/4 - r^2` (equation (4)).
        Not both.
    carry_step : bool
        False (the default): each segment starts with a step of 1 % of it. True: with the step the
        segment before would have taken next (the same length in the plane), and a step grows only
        as far as makes the move about ``0.9 * max_step`` (the move is about proportional to the
        step): fewer samples, and fewer refused steps, along a polyline of many short segments (the
        loops about a cusp, :mod:`symmetric3rpr.loops`).

    Returns
    -------
    delta : ndarray, shape (n, 2)
        The samples of the polyline.
    psi, r : ndarray, shape (n,)
        The continued pose at each sample (:math:`\psi` not wrapped).

    Raises
    ------
    Stalled
        If a step would have to be shorter than rounding.
    TooManySamples
        Beyond :data:`MAX_SAMPLES` samples.
    LevelTooLow
        If :math:`g^2 \le 0` at level ``nu`` (in the slice ``rho1_sq``).
    ValueError, TypeError
        If an input is not as above, or ``(psi, r)`` does not solve :math:`\Phi(\psi, r) =`
        ``waypoints[0]`` (to 1e-6 relative to the waypoints and :math:`(b + |d| + |h|)^2`). The three
        above are ValueErrors too.
    """
    waypoints, psi, r, max_step, scale, g_squared = _check_inputs(
        m, waypoints, psi, r, max_step, scale, nu, rho1_sq
    )
    carry_step = flag("carry_step", carry_step)
    # delta is a length squared: the tolerances are relative to the waypoints' and the geometry's
    # (b + |d| + |h|)^2 (not to 1, which at the scale 1e-3 was 1e-7 of delta)
    size = (m.b + abs(m.d) + abs(m.h)) ** 2 + float(np.max(np.abs(waypoints)))
    tol = 1e-13 * size
    frame, solve = _frames(m)
    here = frame(psi, r)  # the frame of the current sample (see _frames)
    side = math.copysign(1.0, here[7])
    out_d, out_psi, out_r = [np.array(waypoints[0], dtype=float)], [psi], [r]
    g2_of, *where = g_squared or (None, "", "", 0.0)
    g_now = math.sqrt(max(g2_of(float(np.sum(waypoints[0])), r), 0.0)) if g2_of else None
    carried = None  # the step (a length in the plane) the last segment would have taken next
    # the predicted move is at most move + drift <= 1.25 max_step + 1e-12 scale if the step is
    # kept: beyond that it is refused without correcting (the same decision)
    far_move, slack = (1.25 * max_step + 1e-12 * scale) * (1.0 + 1e-12), 1e-12 * scale
    for a, b in zip(waypoints[:-1], waypoints[1:], strict=True):
        (a2, a3), (b2, b3) = (float(v) for v in a), (float(v) for v in b)
        length = max(abs(b2 - a2), abs(b3 - a3), 1e-300)
        s, ds = 0.0, _FIRST_STEP if carried is None or not carry_step else min(carried / length, 1.0)
        # the least step in s: rounding of the points of the segment (and of the pose)
        ds_min = 1e-15 * size / length
        while s < 1.0:
            if len(out_psi) > MAX_SAMPLES:
                raise TooManySamples(
                    f"the continuation along waypoints with max_step = {max_step:g} and scale = "
                    f"{scale:g} needs more than MAX_SAMPLES = {MAX_SAMPLES} samples"
                )
            carried = ds * length
            ds = min(ds, 1.0 - s)
            last = 1.0 - (s + ds) < 1e-12
            t = 1.0 if last else s + ds
            t2, t3 = a2 + t * (b2 - a2), a3 + t * (b3 - a3)
            u, v, _, _ = solve(here, t2, t3)  # tangent predictor
            x, y = psi + u, r + v
            ok, det = False, 0.0
            for _ in range(0 if max(abs(u) * scale, abs(v)) > far_move else 8):
                if not (abs(x) < 1e100 and abs(y) < 1e100):  # Newton diverged
                    break
                there = frame(x, y)  # solve(there, t2, t3), written out (the innermost loop)
                phi2, phi3, j11, j12, j21, j22, allowed, det = there
                e2, e3 = t2 - phi2, t3 - phi3
                if max(abs(e2), abs(e3)) - allowed < tol:
                    ok = True
                    break
                if det != 0:
                    x, y = x + (j22 * e2 - j12 * e3) / det, y + (j11 * e3 - j21 * e2) / det
                else:  # on Gamma: solve's zero correction (x + 0.0 turns -0.0 into 0.0, as it did)
                    x, y = x + 0.0, y + 0.0
            move = max(abs(x - psi) * scale, abs(y - r))
            drift = max(abs(x - psi - u) * scale, abs(y - r - v))
            ok = ok and move <= max_step and drift <= 0.25 * move + slack and det * side > 0
            if ok and g2_of:
                g2 = g2_of(t2 + t3, y)
                if g2 <= 0:
                    raise LevelTooLow(
                        f"g^2 = {g2:.3g} <= 0 {where[0]} {where[1]} = {where[2]:g} on the way (at delta = "
                        f"({t2:.6g}, {t3:.6g})): {where[1]} is too low for these waypoints"
                    )
                ok = abs(math.sqrt(g2) - g_now) <= max_step
            if not ok:
                ds *= 0.5
                if ds < ds_min:
                    raise Stalled(
                        f"the continuation of (psi, r) = ({psi:.6g}, {r:.6g}) along waypoints stalled at "
                        f"delta = ({a2 + s * (b2 - a2):.6g}, {a3 + s * (b3 - a3):.6g}): with max_step = "
                        f"{max_step:g} and scale = {scale:g} a step would be shorter than rounding "
                        "(the path meets Gamma, to rounding)"
                    )
                continue
            psi, r, s, here = x, y, t, there  # accepted: the corrector stopped at (x, y)
            if g2_of:
                g_now = math.sqrt(g2_of(t2 + t3, r))
            out_d.append((t2, t3))
            out_psi.append(psi)
            out_r.append(r)
            ds *= min(1.5, 0.9 * max_step / move) if carry_step and move > 0 else 1.5  # move ~ step
    return np.array(out_d, dtype=float).reshape(-1, 2), np.array(out_psi), np.array(out_r)


def lift(psi, r, g_from, g_to, max_step):
    r"""Samples of a move along :math:`(1, 1, 1)` in the joint space: :math:`(\psi, r)` fixed.

    Along :math:`(1, 1, 1)` the pose keeps :math:`(\psi, r)` and only :math:`g` changes
    (Section V, step 1 of the paper's recipe), so no singularity is met while :math:`g` keeps
    its sign.

    Parameters
    ----------
    psi, r : float
    g_from, g_to : float
        Both of one sign.
    max_step : float
        Positive: the largest step of :math:`g` between samples.

    Returns
    -------
    ndarray, shape (n, 3)
        Poses :math:`(\psi, r, g)` from ``g_from`` to ``g_to`` in equal steps of at most
        ``max_step``, both ends included (a single sample if they are equal).

    Raises
    ------
    ValueError, TypeError
        If an argument is not a finite real number, ``max_step`` not positive, ``g_from`` and
        ``g_to`` of different signs, or more than :data:`MAX_SAMPLES` samples needed.
    """
    psi, r, g_from, g_to = (
        finite_scalar(k, v) for k, v in (("psi", psi), ("r", r), ("g_from", g_from), ("g_to", g_to))
    )
    max_step = positive_scalar("max_step", max_step)
    n = int(np.ceil(min(abs(g_to - g_from) / max_step, 2.0 * MAX_SAMPLES) - 1e-9))
    if n > MAX_SAMPLES:
        raise ValueError(
            f"a lift from g_from = {g_from:g} to g_to = {g_to:g} in steps of max_step = {max_step:g} "
            f"would take more than MAX_SAMPLES = {MAX_SAMPLES} samples"
        )
    if g_from * g_to < 0:
        raise ValueError(
            f"g_from and g_to must be of one sign (a move along (1, 1, 1) at fixed (psi, r) "
            f"keeps the sign of g), got g_from = {g_from:g}, g_to = {g_to:g}"
        )
    n = max(0, int(np.ceil(abs(g_to - g_from) / max_step - 1e-9)))
    g = np.linspace(g_from, g_to, n + 1)  # a single sample if there is nothing to do
    return np.stack([np.full_like(g, psi), np.full_like(g, r), g], axis=-1)
