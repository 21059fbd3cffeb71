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
"""

from __future__ import annotations

import numpy as np

from ._validation import finite_array

__all__ = ["to_rigid_motion", "from_rigid_motion", "wrap_psi", "canonical_pose"]

TWO_PI = 2.0 * np.pi


def wrap_psi(psi):
    r"""Reduce an angle modulo :math:`\pi` into :math:`[-\pi/2, \pi/2)`."""
    psi = np.asarray(psi, dtype=float)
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
    psi, r, g = np.broadcast_arrays(*(np.asarray(v, dtype=float) for v in (psi, r, g)))
    k = np.floor((psi + np.pi / 2) / np.pi)
    sign = np.where(np.mod(k, 2) == 0, 1.0, -1.0)
    return wrap_psi(psi), sign * r, sign * g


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
    psi = wrap_psi((phi - np.pi) / 2.0)
    c, s = np.cos(psi), np.sin(psi)
    r = 0.5 * (x * c + y * s)
    g = 0.5 * (-x * s + y * c)
    return psi, r, g
