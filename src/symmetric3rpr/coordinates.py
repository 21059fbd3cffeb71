r"""Alternative coordinates for the workspace (Section II of the paper).

A pose of the manipulator is the glide reflection :math:`S` sending the base
triangle :math:`A_1A_2A_3` onto the platform :math:`B_1B_2B_3`. It is encoded by
:math:`(\psi, r, g)`: the reflection in the line
:math:`\Delta: x\cos\psi + y\sin\psi = r` followed by the translation
:math:`2g(-\sin\psi, \cos\psi)` along :math:`\Delta`. The usual coordinates are
those of the rigid motion :math:`R` (angle :math:`\varphi`, translation
:math:`(x, y)`) carrying the half-line :math:`[A_1A_2)` to :math:`[B_1B_2)`.

The angle :math:`\psi` is taken in :math:`[-\pi/2, \pi/2)` and
:math:`(\psi, r, g)` is identified with :math:`(\psi + \pi, -r, -g)`.

The joint space has the coordinates :math:`(\rho_1^2, \rho_2^2, \rho_3^2)` and,
from Sections III-V, :math:`(\nu, \delta_2, \delta_3)` with
:math:`\delta_i = (\rho_i^2 - \rho_1^2)/4` (equations (7)-(8)) and
:math:`\nu = \rho_1^2 + \rho_2^2 + \rho_3^2 = 3\rho_1^2 + 4(\delta_2 + \delta_3)`.
The conversions between them, and :math:`g^2 = \rho_1^2/4 - r^2` (equation (4)),
are written here once. ``delta`` always has shape (..., 2), :math:`(\delta_2, \delta_3)`.
"""

from __future__ import annotations

import numpy as np

from ._validation import finite_array, last_axis

__all__ = [
    "to_rigid_motion",
    "from_rigid_motion",
    "wrap_psi",
    "canonical_pose",
    "nu_from_rho1_sq",
    "rho1_sq_from_nu",
    "g_squared_from_nu",
    "g_squared_from_rho1_sq",
    "joint_from_nu_delta",
    "nu_delta_from_joint",
]

TWO_PI = 2.0 * np.pi


def wrap_psi(psi):
    r"""Reduce an angle modulo :math:`\pi` into :math:`[-\pi/2, \pi/2)`.

    Section II: the paper takes :math:`\psi \in [-\pi/2, \pi/2]` and identifies :math:`(-\pi/2, r, g)` with :math:`(\pi/2, -r, -g)`.

    Parameters
    ----------
    psi : array_like
        Finite angles (:func:`symmetric3rpr._validation.finite_array`).

    Returns
    -------
    ndarray
    """
    return _wrap_psi(finite_array("psi", psi))


def _wrap_psi(psi):
    """:func:`wrap_psi` of a float array, unchecked."""
    out = np.mod(psi + np.pi / 2, np.pi) - np.pi / 2
    # np.mod may round up to exactly pi: keep the interval half-open.
    return np.where(out >= np.pi / 2, out - np.pi, out)


def canonical_pose(psi, r, g):
    r"""Representative of :math:`(\psi, r, g)` with :math:`\psi \in [-\pi/2, \pi/2)`.

    Applies the identification :math:`(\psi, r, g) = (\psi + \pi, -r, -g)` of
    Section II as many times as needed.

    Returns
    -------
    psi, r, g : ndarray
    """
    psi, r, g = np.broadcast_arrays(finite_array("psi", psi), finite_array("r", r), finite_array("g", g))
    wrapped = _wrap_psi(psi)
    # The half-turns from the representative itself: a separate floor((psi + pi/2) / pi) can round
    # the other way next to psi = +-pi/2 and flip (r, g) for the wrong turn.
    k = np.round((psi - wrapped) / np.pi)
    sign = np.where(np.mod(k, 2) == 0, 1.0, -1.0)
    return wrapped, sign * r, sign * g


def to_rigid_motion(psi, r, g):
    r"""Rigid motion :math:`(\varphi, x, y)` of the pose :math:`(\psi, r, g)`.

    Equations (1)-(3):
    :math:`\varphi = 2\psi + \pi \pmod{2\pi}`,
    :math:`x = 2(r\cos\psi - g\sin\psi)`,
    :math:`y = 2(r\sin\psi + g\cos\psi)`.

    Parameters
    ----------
    psi, r, g : array_like
        Glide-reflection coordinates; broadcast together.

    Returns
    -------
    phi : ndarray
        Rotation angle in :math:`[0, 2\pi)`.
    x, y : ndarray
        Translation of the rigid motion (position of :math:`B_1`).

    Examples
    --------
    The goal pose of Section V, and back (:func:`from_rigid_motion`):

    >>> import numpy as np
    >>> from symmetric3rpr import from_rigid_motion, to_rigid_motion
    >>> phi, x, y = to_rigid_motion(np.pi / 4, 1.1, 0.4)
    >>> round(float(phi / np.pi), 6), round(float(x), 4), round(float(y), 4)  # phi = 3 pi/2
    (1.5, 0.9899, 2.1213)
    >>> print(np.round(from_rigid_motion(phi, x, y), 6))
    [0.785398 1.1      0.4     ]
    """
    psi = finite_array("psi", psi)
    r = finite_array("r", r)
    g = finite_array("g", g)
    psi, r, g = np.broadcast_arrays(psi, r, g)
    c, s = np.cos(psi), np.sin(psi)
    phi = np.mod(2.0 * psi + np.pi, TWO_PI)
    phi = np.where(phi >= TWO_PI, 0.0, phi)
    x = 2.0 * (r * c - g * s)
    y = 2.0 * (r * s + g * c)
    return phi, x, y


def from_rigid_motion(phi, x, y):
    r"""Glide-reflection coordinates :math:`(\psi, r, g)` of a rigid motion.

    Inverts equations (1)-(3), choosing :math:`\psi \in [-\pi/2, \pi/2)`
    (the other representative is :math:`(\psi + \pi, -r, -g)`).

    Parameters
    ----------
    phi, x, y : array_like
        Rotation angle and translation of the rigid motion :math:`R`.

    Returns
    -------
    psi, r, g : ndarray
    """
    phi = finite_array("phi", phi)
    x = finite_array("x", x)
    y = finite_array("y", y)
    phi, x, y = np.broadcast_arrays(phi, x, y)
    psi = _wrap_psi((phi - np.pi) / 2.0)
    c, s = np.cos(psi), np.sin(psi)
    r = 0.5 * (x * c + y * s)
    g = 0.5 * (-x * s + y * c)
    return psi, r, g


# ------------------------------------------------------------ joint-space coordinates
def _rho1_sq(nu, delta_sum):
    r""":math:`\rho_1^2 = (\nu - 4(\delta_2 + \delta_3))/3`, unchecked (floats or arrays)."""
    return (nu - 4.0 * delta_sum) / 3.0


def g_squared_from_nu_unchecked(nu, delta_sum, r):
    r""":func:`g_squared_from_nu` without the input checks, from :math:`\delta_2 + \delta_3`.

    :math:`g^2 = \rho_1^2/4 - r^2` at level :math:`\nu` (equation (4)), for the inner loop of
    :func:`symmetric3rpr.continuation.continue_poses` (scalars there; arrays broadcast).

    Parameters
    ----------
    nu, delta_sum, r : float or ndarray
        :math:`\nu`, :math:`\delta_2 + \delta_3` and :math:`r`, not checked.

    Returns
    -------
    float or ndarray
    """
    return _g_squared_rho1(_rho1_sq(nu, delta_sum), r)


def _g_squared_rho1(rho1_sq, r):
    return rho1_sq / 4.0 - r * r


def g_squared_from_rho1_sq(rho1_sq, r):
    r""":math:`g^2 = \rho_1^2/4 - r^2`, equation (4) (:math:`\rho_1^2 = 4(r^2 + g^2)`); real :math:`g` where :math:`\ge 0`.

    Parameters
    ----------
    rho1_sq, r : array_like
        Broadcast together.

    Returns
    -------
    ndarray
    """
    return _g_squared_rho1(finite_array("rho1_sq", rho1_sq), finite_array("r", r))


def _delta_sum(delta):
    delta = last_axis("delta", delta, 2)
    return delta[..., 0] + delta[..., 1]


def nu_from_rho1_sq(rho1_sq, delta):
    r""":math:`\nu = 3\rho_1^2 + 4(\delta_2 + \delta_3)` (Section V, from (7)-(8)).

    Parameters
    ----------
    rho1_sq : array_like
    delta : array_like, shape (..., 2)
        :math:`(\delta_2, \delta_3)`; broadcast with ``rho1_sq``.

    Returns
    -------
    ndarray
    """
    return 3.0 * finite_array("rho1_sq", rho1_sq) + 4.0 * _delta_sum(delta)


def rho1_sq_from_nu(nu, delta):
    r""":math:`\rho_1^2 = (\nu - 4(\delta_2 + \delta_3))/3`, the inverse of :func:`nu_from_rho1_sq`.

    From equations (4)-(8), with :math:`\nu` of Section V.

    Parameters
    ----------
    nu : array_like
    delta : array_like, shape (..., 2)

    Returns
    -------
    ndarray
    """
    return _rho1_sq(finite_array("nu", nu), _delta_sum(delta))


def g_squared_from_nu(nu, delta, r):
    r""":math:`g^2 = (\nu - 4(\delta_2 + \delta_3))/12 - r^2`: equation (4), :math:`\rho_1^2 = 4(r^2 + g^2)`.

    The pose over the point :math:`(\delta_2, \delta_3)` with parameter ``r`` at
    the level :math:`\nu`; it is real where the result is :math:`\ge 0`.

    Parameters
    ----------
    nu : array_like
    delta : array_like, shape (..., 2)
    r : array_like

    Returns
    -------
    ndarray
    """
    return g_squared_from_nu_unchecked(finite_array("nu", nu), _delta_sum(delta), finite_array("r", r))


def joint_from_nu_delta(nu, delta):
    r"""The joint point :math:`(\rho_1^2, \rho_2^2, \rho_3^2)` of :math:`(\nu, \delta_2, \delta_3)`.

    :math:`\rho_1^2` from :func:`rho1_sq_from_nu`, :math:`\rho_i^2 = \rho_1^2 + 4\delta_i`
    (equations (7)-(8)).

    Parameters
    ----------
    nu : array_like, shape (...)
    delta : array_like, shape (..., 2)

    Returns
    -------
    ndarray, shape (..., 3)

    Examples
    --------
    >>> from symmetric3rpr import joint_from_nu_delta, nu_delta_from_joint
    >>> print(joint_from_nu_delta(10.0, [0.5, -0.25]))  # rho1^2 = (10 - 4 (0.5 - 0.25)) / 3
    [3. 5. 2.]
    >>> nu, delta = nu_delta_from_joint([3.0, 5.0, 2.0])
    >>> float(nu), delta.tolist()
    (10.0, [0.5, -0.25])
    """
    delta = last_axis("delta", delta, 2)
    rho1_sq = np.asarray(rho1_sq_from_nu(nu, delta))
    rho1_sq, d2, d3 = np.broadcast_arrays(rho1_sq, delta[..., 0], delta[..., 1])
    return np.stack([rho1_sq, rho1_sq + 4.0 * d2, rho1_sq + 4.0 * d3], axis=-1)


def nu_delta_from_joint(rho_sq):
    r""":math:`(\nu, (\delta_2, \delta_3))` of joint points :math:`(\rho_1^2, \rho_2^2, \rho_3^2)`.

    :math:`\nu = \rho_1^2 + \rho_2^2 + \rho_3^2` and
    :math:`\delta_i = (\rho_i^2 - \rho_1^2)/4` (equations (7)-(8)).

    Parameters
    ----------
    rho_sq : array_like, shape (..., 3)

    Returns
    -------
    nu : ndarray, shape (...)
    delta : ndarray, shape (..., 2)
    """
    rho_sq = last_axis("rho_sq", rho_sq, 3)
    delta = (rho_sq[..., 1:] - rho_sq[..., :1]) / 4.0
    return rho_sq.sum(axis=-1), delta
