r"""The singular surfaces for drawing: :math:`\Sigma_1, \Sigma_2, S_1, S_2`, their slices and sections.

Section III: :math:`\Sigma_1 = \{r = r_\Gamma(\psi)\}` (equation (11)) and
:math:`\Sigma_2 = \{g = 0\}` in the workspace :math:`(\psi, r, g)`; their images
:math:`S_1` (parameterised by :math:`(\psi, g)`) and :math:`S_2` (by
:math:`(\psi, r)`, equations (15)-(17)) in the joint space
:math:`(\rho_1^2, \rho_2^2, \rho_3^2)`. Section V: the sections
:math:`\nu = \rho_1^2 + \rho_2^2 + \rho_3^2 = k` in the :math:`(\delta_2, \delta_3)` plane.

Every curve is an array of points with NaN where it leaves the real joint
space, so that matplotlib draws it broken there.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ._validation import count, finite_array, finite_scalar, finite_vector, takes_manipulator
from .coordinates import g_squared_from_rho1_sq, joint_from_nu_delta, nu_from_rho1_sq, rho1_sq_from_nu
from .cusps import bifurcation_values, cusp_count
from .kinematics import Manipulator
from .singularities import critical_r, cusp_angles, cusp_points, cusp_radii

__all__ = [
    "sigma1",
    "s1_points",
    "s2_points",
    "cusp_lines",
    "cusp_half_lines",
    "s1_slice",
    "s2_slice",
    "s1_slice_double_solutions",
    "s1_slice_turn_backs",
    "turn_backs_on_random_geometries",
    "NuSection",
    "nu_section",
    "s2_section_r",
    "lowest_nu",
]


def _count(name, n, minimum=4):
    return count(name, n, minimum)


@takes_manipulator
def sigma1(m, psi, g):
    r"""Points :math:`(\psi, r_\Gamma(\psi), g)` of :math:`\Sigma_1`, array (..., 3).

    Section III-A: the critical surface over the jacobian curve :math:`\Gamma` of equation (11).
    """
    psi = finite_array("psi", psi)
    g = finite_array("g", g)
    psi, g = np.broadcast_arrays(psi, g)
    return np.stack([psi, critical_r(m, psi), g], axis=-1)


@takes_manipulator
def s1_points(m, psi, g):
    r"""Points of :math:`S_1` parameterised by :math:`(\psi, g)`: equations (4)-(6) on :math:`\Sigma_1`."""
    p = sigma1(m, psi, g)
    return m.leg_lengths_squared(p[..., 0], p[..., 1], p[..., 2])


@takes_manipulator
def s2_points(m, psi, r):
    r"""Points of :math:`S_2` parameterised by :math:`(\psi, r)`: equations (4)-(6) at :math:`g = 0`."""
    return m.leg_lengths_squared(psi, r, 0.0)


@takes_manipulator
def cusp_lines(m, g):
    r"""The three lines of cusps :math:`(\psi_\mathrm{cusp}, r_\mathrm{cusp}, g)` on :math:`\Sigma_1`.

    Section IV: :math:`\psi_\mathrm{cusp}` from equation (14), :math:`r_\mathrm{cusp}` from equation (11).

    Parameters
    ----------
    m : Manipulator
    g : float or array_like, shape (n,)
        A number or a 1-D array (else a ValueError naming ``g``).

    Returns
    -------
    ndarray, shape (3, len(g), 3)
    """
    g = finite_vector("g", g)
    psi = cusp_angles(m)[:, None] + 0.0 * g
    return np.stack([psi, cusp_radii(m)[:, None] + 0.0 * g, g + 0.0 * psi], axis=-1)


@takes_manipulator
def cusp_half_lines(m, g):
    r"""Images in the joint space of :func:`cusp_lines`: half-lines parallel to :math:`(1,1,1)`.

    Section IV, through equations (4)-(6).

    Returns
    -------
    ndarray, shape (3, len(g), 3)
        The origins (:math:`g = 0`) have :math:`\rho_1^2` equal to the bifurcation values.
    """
    p = cusp_lines(m, g)
    return m.leg_lengths_squared(p[..., 0], p[..., 1], p[..., 2])


def _slice_level(c):
    c = finite_scalar("rho1_sq", c)
    if c < 0:
        raise ValueError(f"rho1_sq must be nonnegative: the slice rho1^2 = {c:g} is outside the joint space")
    return c


@takes_manipulator
def s1_slice(m, rho1_sq, n=1201):
    r"""The slice of :math:`S_1` at :math:`\rho_1^2 = c`, as a curve in the :math:`(\rho_2^2, \rho_3^2)` plane.

    Section III-C, Figures 5 and 6; the curve C of equation (12).

    Points :math:`(\psi, r_\Gamma(\psi), g)` of :math:`\Sigma_1` with
    :math:`4(r_\Gamma^2 + g^2) = c` and :math:`g` real; :math:`\psi` runs over
    an interval of length :math:`\pi`.

    Returns
    -------
    ndarray, shape (n, 2)
        NaN where :math:`g` is not real (:math:`c < 4 r_\Gamma(\psi)^2`).
    """
    c = _slice_level(rho1_sq)
    n = _count("n", n)
    psi = cusp_angles(m)[0] + np.linspace(0.0, np.pi, n)
    r = critical_r(m, psi)
    delta = m.deltas(psi, r)
    pts = joint_from_nu_delta(nu_from_rho1_sq(c, delta), delta)[:, 1:]
    pts[g_squared_from_rho1_sq(c, r) < 0] = np.nan
    return pts


@takes_manipulator
def s1_slice_double_solutions(m, rho1_sq, n=401, gap=1e-3):
    r"""Whether the direct kinematics finds a double solution at each sampled point of a slice of :math:`S_1`.

    The points of :func:`s1_slice` with a real :math:`g`, away from the cusps (farther than
    :math:`10^{-6} \max(b, |d|, |h|)^2` from :math:`c + 4\,\mathrm{cusp}`, where the root of (9) is
    triple), are solved
    by :meth:`~symmetric3rpr.kinematics.Manipulator.direct_kinematics`; a point has a double
    solution when two of its solutions :math:`(\psi, r)` (one per pair :math:`\pm g`) have angles
    closer than ``gap`` modulo :math:`\pi` (the copies of a double root at :math:`\psi = \pm\pi/2`
    may fall on either side). A double root of (9) is computed to about :math:`\sqrt{\varepsilon}`, so its
    two copies are about :math:`10^{-8}` apart: ``gap`` separates them from distinct roots.

    Parameters
    ----------
    m : Manipulator
    rho1_sq : float
        The level :math:`c \ge 0` of :math:`\rho_1^2`.
    n : int
        Samples of the slice (at least 4).
    gap : float
        Largest angle between the two copies of a double solution, in :math:`(0, 0.1]`.

    Returns
    -------
    ndarray of bool, shape (k,)
        One per kept sample; all True is what Section III says.
    """
    c = _slice_level(rho1_sq)
    gap = finite_scalar("gap", gap)
    if not 0 < gap <= 0.1:
        raise ValueError(f"gap must be in (0, 0.1], got {gap!r}")
    curve = s1_slice(m, c, n=n)
    curve = curve[~np.isnan(curve).any(axis=1)]
    near = 1e-6 * m.size**2  # the joint space's squares scale with the manipulator's
    away = np.min(np.linalg.norm(curve[:, None] - (c + 4 * cusp_points(m)), axis=-1), axis=1) > near
    curve = curve[away]
    found = m.direct_kinematics(np.column_stack([np.full(len(curve), c), curve]))[..., 0]  # (k, 6)
    angles = np.sort(found[:, ::2], axis=1)  # one angle per pair +-g, NaN last
    gaps = np.diff(angles, axis=1)
    # psi is an angle modulo pi: two copies of a double root at psi = +-pi/2 are the first and the last
    last = np.take_along_axis(angles, np.sum(~np.isnan(angles), axis=1, keepdims=True) - 1, axis=1)
    gaps = np.column_stack([gaps, angles[:, :1] + np.pi - last])
    return np.nanmin(np.where(np.isnan(gaps), np.inf, gaps), axis=1) < gap


@takes_manipulator
def s1_slice_turn_backs(m, rho1_sq, n=3001):
    r"""The cusps of a slice of :math:`S_1` counted on its samples: where the sampled curve turns back.

    A count independent of the bifurcation values (:func:`symmetric3rpr.cusps.cusp_count`): the
    curve :func:`s1_slice` turns back at a cusp, so two successive steps there point in opposite
    directions (negative dot product). The curve is closed (its first and last samples are the same
    point), so the step across that point counts too; NaN samples (no real :math:`g`) count for
    nothing.

    Parameters
    ----------
    m : Manipulator
    rho1_sq : float
        The slice's level :math:`c \ge 0`.
    n : int
        How many samples of :func:`s1_slice` (at least 4).

    Returns
    -------
    int
        The number of turn-backs: the cusps of the slice, 0 to 3.
    """
    curve = s1_slice(m, rho1_sq, n=n)
    step = np.diff(curve, axis=0)
    turn_back = np.sum(step[:-1] * step[1:], axis=-1) < 0  # NaN compares False
    wrap = np.sum(step[-1] * step[0]) < 0
    return int(np.sum(turn_back) + wrap)


def turn_backs_on_random_geometries(n_geometries=40, seed=4, samples=3000):
    r"""Section IV's count of cusps against the turn-backs of the slices, on random geometries.

    ``n_geometries`` geometries with :math:`b \in [0.5, 2]`, :math:`d \in [-1, 2]`,
    :math:`h \in [0.3, 2]` (numpy's generator of ``seed``); for each, levels below, between and
    above its bifurcation values (the middles of the gaps, half the first, 1.5 times the last plus
    0.1), those within 1e-3 of a value left out. At each level, :func:`s1_slice_turn_backs` with
    ``samples`` samples against :func:`symmetric3rpr.cusps.cusp_count`.

    Returns
    -------
    (agree, total) : tuple of int
        The slices where the two counts agree, and the slices tried.
    """
    n_geometries = count("n_geometries", n_geometries, 1, 10_000)
    samples = count("samples", samples, 4, 10**6)
    rng = np.random.default_rng(count("seed", seed, 0, 2**63 - 1))
    agree = total = 0
    geometry = zip(
        rng.uniform(0.5, 2, n_geometries),
        rng.uniform(-1, 2, n_geometries),
        rng.uniform(0.3, 2, n_geometries),
        strict=True,
    )
    for b, d, h in geometry:
        m = Manipulator(b, d, h)
        betas = bifurcation_values(m)
        cuts = np.concatenate([[0.5 * betas[0]], (betas[:-1] + betas[1:]) / 2, [1.5 * betas[-1] + 0.1]])
        cuts = cuts[np.min(np.abs(cuts[:, None] - betas), axis=1) > 1e-3]  # stay off the betas
        for c in cuts:
            total += 1
            agree += s1_slice_turn_backs(m, c, n=samples) == cusp_count(m, c)
    return int(agree), int(total)


@takes_manipulator
def s2_slice(m, rho1_sq, n=1201):
    r"""The slice of :math:`S_2` at :math:`\rho_1^2 = c` in the :math:`(\rho_2^2, \rho_3^2)` plane.

    On :math:`\Sigma_2` (:math:`g = 0`), :math:`\rho_1 = 2r` so :math:`r = \sqrt{c}/2`
    with :math:`\psi` over a full turn (equations (15)-(17)); a closed curve.

    Returns
    -------
    ndarray, shape (n, 2)
    """
    c = _slice_level(rho1_sq)
    n = _count("n", n)
    psi = np.linspace(-np.pi / 2, 3 * np.pi / 2, n)
    return m.leg_lengths_squared(psi, np.sqrt(c) / 2.0, 0.0)[..., 1:]


@dataclass(frozen=True)
class NuSection:
    r"""The section :math:`\nu = k` of the singular surfaces, in the :math:`(\delta_2, \delta_3)` plane.

    Attributes
    ----------
    nu : float
    s1 : ndarray, shape (n, 2)
        The part of the deltoid :math:`C` inside the joint space at this level (NaN elsewhere).
    s2 : ndarray, shape (n, 2)
        The section of :math:`S_2`, a closed curve when it is one (NaN where it does not exist).
    deltoid : ndarray, shape (n, 2)
        The whole curve :math:`C`.
    """

    nu: float
    s1: np.ndarray
    s2: np.ndarray
    deltoid: np.ndarray


@takes_manipulator
def nu_section(m, nu, n=1201):
    r"""Section :math:`\nu = \rho_1^2 + \rho_2^2 + \rho_3^2 = k` of :math:`S_1` and :math:`S_2` (Section V).

    In the coordinates :math:`(\nu, \delta_2, \delta_3)`,
    :math:`\rho_1^2 = (\nu - 4\delta_2 - 4\delta_3)/3`. :math:`S_1` cuts the
    plane in the part of :math:`C` where :math:`\rho_1^2 \ge 4 r_\Gamma^2`;
    :math:`S_2` (:math:`g = 0`, :math:`\rho_1^2 = 4r^2`) in the points
    :math:`\Phi(\psi, r)` with :math:`12 r^2 - 8(a_2 + a_3) r + 4(a_2^2 + a_3^2) = k`,
    :math:`a_2 = b\cos\psi`, :math:`a_3 = d\cos\psi + h\sin\psi`, taking the
    larger root over a full turn of :math:`\psi`.

    Parameters
    ----------
    m : Manipulator
    nu : float
        The level :math:`k \ge 0`.
    n : int
        Samples of :math:`C`, and of the turn of :math:`\psi` that traces :math:`S_2`.

    Returns
    -------
    NuSection
    """
    k = finite_scalar("nu", nu)
    if k < 0:
        raise ValueError(f"nu must be nonnegative: the section nu = {k:g} is outside the joint space")
    n = _count("n", n)
    psi = cusp_angles(m)[0] + np.linspace(0.0, np.pi, n)
    r = critical_r(m, psi)
    C = m.deltas(psi, r)
    s1 = C.copy()
    s1[g_squared_from_rho1_sq(rho1_sq_from_nu(k, C), r) < 0] = np.nan

    phi = np.linspace(-np.pi / 2, 3 * np.pi / 2, n)
    mid, spread_sq = s2_section_r(m, k, phi)
    real = spread_sq >= 0
    s2 = m.deltas(phi, mid + np.sqrt(np.where(real, spread_sq, 0.0)))
    s2[~real] = np.nan
    return NuSection(nu=k, s1=s1, s2=s2, deltoid=C)


@takes_manipulator
def s2_section_r(m, nu, psi):
    r"""The :math:`r` of the points of :math:`S_2` over the angle :math:`\psi` in the section :math:`\nu = k`.

    On :math:`\Sigma_2` (:math:`g = 0`, :math:`\rho_1^2 = 4r^2`), equations (4)-(6) give
    :math:`\nu = 12 r^2 - 8(a_2 + a_3) r + 4(a_2^2 + a_3^2)`, with
    :math:`a_2 = b\cos\psi`, :math:`a_3 = d\cos\psi + h\sin\psi`: a quadratic in
    :math:`r` whose roots are :math:`r_\pm = \bar r \pm \sqrt{w}`,

    .. math::
        \bar r = \frac{a_2 + a_3}{3}, \qquad
        w = \bar r^2 - \frac{4(a_2^2 + a_3^2) - k}{12}
          = \frac{3k - 8(a_2^2 - a_2 a_3 + a_3^2)}{36},

    real where :math:`w \ge 0`. The section of :math:`S_2` is :math:`\Phi(\psi, r_\pm)`;
    :math:`r_\mp(\psi + \pi) = -r_\pm(\psi)` gives the same points.

    Parameters
    ----------
    m : Manipulator
    nu : float
        The level :math:`k`.
    psi : array_like

    Returns
    -------
    mid, spread_sq : ndarray
        :math:`\bar r` and :math:`w`.
    """
    nu = finite_scalar("nu", nu)
    a2, a3 = m.axis_offsets(psi)
    mid = (a2 + a3) / 3.0
    return mid, mid * mid - (4.0 * (a2 * a2 + a3 * a3) - nu) / 12.0


@takes_manipulator
def lowest_nu(m):
    r"""The smallest :math:`\nu = \rho_1^2 + \rho_2^2 + \rho_3^2` over the workspace.

    From equations (4)-(6),
    :math:`\nu = 4\,(r^2 + (a_2 - r)^2 + (a_3 - r)^2 + 3g^2)` with
    :math:`a_2 = b\cos\psi`, :math:`a_3 = d\cos\psi + h\sin\psi`; its minimum
    over :math:`r` and :math:`g` is :math:`\tfrac83 (a_2^2 - a_2 a_3 + a_3^2)`,
    a quadratic form in :math:`(\cos\psi, \sin\psi)` whose least eigenvalue
    gives the minimum over :math:`\psi`. Sections :math:`\nu = k` with
    :math:`k` below it are empty.
    """
    A = np.array([[m.b, 0.0], [m.d, m.h]])
    K = np.array([[1.0, -0.5], [-0.5, 1.0]])
    return float(8.0 / 3.0 * np.linalg.eigvalsh(A.T @ K @ A)[0])
