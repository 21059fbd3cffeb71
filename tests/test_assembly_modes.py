"""Section V: aspects, characteristic curves and assembly-mode labels, checked against brute force."""

import numpy as np
import pytest
from hypothesis import assume, example, given, note
from hypothesis import strategies as st

from symmetric3rpr import (
    GOAL_POSE,
    Manipulator,
    canonical_pose,
    joint_from_nu_delta,
    nu_delta_from_joint,
    paper_example,
)
from symmetric3rpr import assembly_modes as am
from symmetric3rpr.assembly_modes import start_with_label
from symmetric3rpr.example import goal_pose as example_goal
from symmetric3rpr.example_plan import example_start
from symmetric3rpr.segments import pose_resolution
from symmetric3rpr.singularities import SINGULAR_TOL

from .conftest import geometries, poses

SEEDS = st.integers(0, 2**32 - 1)


# ------------------------------------------------------------- helpers (tests only)
def dense_deltoid(m, n=200001):
    """Dense samples of C = Phi(Gamma), with their parameters psi over one period."""
    psi = np.linspace(-np.pi / 2, np.pi / 2, n, endpoint=False)
    return psi, m.deltas(psi, m.critical_r(psi))


def nearest_on_c(m, points, n=200001):
    """Distance from points (k, 2) to C and the parameter of the nearest sample (brute force)."""
    psi, C = dense_deltoid(m, n)
    d2 = np.sum((points[:, None, :] - C[None, :, :]) ** 2, axis=-1)
    i = np.argmin(d2, axis=1)
    return np.sqrt(d2[np.arange(len(points)), i]), psi[i]


def r_bound(m, delta):
    """An upper bound of |r| over every real (psi, r) with Phi(psi, r) = delta (equations (7)-(8)).

    With a = (a2, a3) = (b cos psi, d cos psi + h sin psi) = A (cos psi, sin psi), A = [[b, 0], [d, h]],
    (7)-(8) give 2 r |a|^2 = a2^3 + a3^3 - a . delta, so |r| <= (|a| + |delta| / |a|) / 2. |a| lies
    between the singular values of A, whose product is |b h| and whose largest is at most
    F = sqrt(b^2 + d^2 + h^2): |r| <= F (1 + |delta| / |b h|) / 2. The bound grows like 1 / |h| (on a
    thin triangle a root psi near the zero of a3 carries a large r, as issue 14 found)."""
    frob = np.sqrt(m.b**2 + m.d**2 + m.h**2)
    return 0.5 * frob * (1.0 + np.linalg.norm(delta, axis=-1) / abs(m.b * m.h))


def big_rho1(m, delta):
    """Levels rho1^2 (one per point of delta) high enough that every (psi, r) over that point has a
    real g, well away from 0 (g^2 = rho1^2 / 4 - r^2, equation (4)), and no higher than needed: the
    (psi, r) do not depend on rho1^2, but delta = (rho_i^2 - rho1^2) / 4 loses precision as it grows.

    A first level from r_bound finds every (psi, r) (g^2 >= 3 R^2); the level returned is the same
    margin over the largest |r| actually found (far smaller on thin triangles, where r_bound is
    reached only in a direction no root takes)."""
    delta = np.asarray(delta, dtype=float)
    first = 16.0 * r_bound(m, delta) ** 2 + 1.0
    sols = m.direct_kinematics(np.stack([first, first + 4 * delta[:, 0], first + 4 * delta[:, 1]], axis=-1))
    r_max = np.nanmax(np.abs(sols[..., 1]), axis=-1, initial=0.0)
    return 16.0 * r_max**2 + 1.0


def solution_count(m, delta):
    """Number of real (psi, r) solutions of Phi = delta, from the package's direct kinematics at a
    level rho1^2 large enough that every one has a real g (independent of the discriminant)."""
    delta = np.asarray(delta, dtype=float)
    rho1 = big_rho1(m, delta)
    rho = np.stack([rho1, rho1 + 4 * delta[:, 0], rho1 + 4 * delta[:, 1]], axis=-1)
    sols = m.direct_kinematics(rho)
    return np.sum(~np.isnan(sols[..., 0]), axis=-1) // 2


def phi_and_jacobian(m, psi, r):
    """Phi (equations (7)-(8)) and its jacobian, written out again for the test continuation."""
    c, s = np.cos(psi), np.sin(psi)
    a2, a3 = m.b * c, m.d * c + m.h * s
    da2, da3 = -m.b * s, -m.d * s + m.h * c
    phi = np.array([a2 * a2 - 2 * a2 * r, a3 * a3 - 2 * a3 * r])
    return phi, np.array([[2 * da2 * (a2 - r), -2 * a2], [2 * da3 * (a3 - r), -2 * a3]])


def gamma_r(m, psi):
    """Equation (11), written out again."""
    b, d, h = m.b, m.d, m.h
    c, s = np.cos(psi), np.sin(psi)
    return c / h * ((h * h + b * d - d * d) * c * s + (2 * d - b) * h * c * c + (b - d) * h)


def continue_psi_r(m, psi, r, path, n=200):
    """Newton continuation of (psi, r) along a polyline in the (delta2, delta3) plane.

    Returns (ok, psi, r, closest): ok is False if Newton fails to follow a nearby solution (the
    solution ran into the fold Gamma), closest is min |r - r_Gamma(psi)| along the way.
    """
    x = np.array([psi, r], dtype=float)
    closest = abs(gamma_r(m, x[0]) - x[1])
    side = np.sign(gamma_r(m, x[0]) - x[1])
    for a, b in zip(path[:-1], path[1:], strict=True):
        for s in np.linspace(0, 1, n + 1)[1:]:
            target = a + s * (b - a)
            y = x.copy()
            for _ in range(30):
                phi, jac = phi_and_jacobian(m, y[0], y[1])
                res = target - phi
                if np.max(np.abs(res)) < 1e-12:
                    break
                y = y + np.linalg.solve(jac, res)
            else:
                return False, x[0], x[1], closest
            if np.max(np.abs(y - x)) > 0.1 or np.sign(gamma_r(m, y[0]) - y[1]) != side:
                return False, x[0], x[1], closest
            x = y
            closest = min(closest, abs(gamma_r(m, x[0]) - x[1]))
    return True, x[0], x[1], closest


def random_joint_points(m, rng, n):
    """Points of the (delta2, delta3) plane around C."""
    C = m.deltoid(301)
    o = C.mean(axis=0)
    span = np.max(np.abs(C - o), axis=0)
    return o + rng.uniform(-1.6, 1.6, (n, 2)) * span


# ----------------------------------------------------------- characteristic curves
@given(geometries(), SEEDS)
def test_characteristic_curves_are_mapped_onto_c(m, seed):
    """Phi(psi, c(psi)) lies on C: within rounding of a dense sampling of C, and the cubic (9) has a
    double root there (its discriminant vanishes relative to its size)."""
    rng = np.random.default_rng(seed)
    psi = rng.uniform(-np.pi / 2, np.pi / 2, 6)
    c = m.characteristic_r(psi)
    assert c.shape == (6, 2)
    pts = m.deltas(np.repeat(psi, 2), c.ravel())
    dist, _ = nearest_on_c(m, pts, 40001)
    scale = np.max(np.abs(m.deltoid(301)))
    assert np.all(dist < 2e-3 * scale)
    # Double root of the homogeneous cubic: P and dP/dtheta vanish at the partner angle.
    partners = am.characteristic_partners(m, psi).ravel()
    coef = m.cubic_coefficients(pts[:, 0], pts[:, 1])  # p3 t^3 + p2 t^2 + p1 t + p0
    cs, sn = np.cos(partners), np.sin(partners)
    P = coef[:, 3] * cs**3 + coef[:, 2] * cs**2 * sn + coef[:, 1] * cs * sn**2 + coef[:, 0] * sn**3
    dP = (
        -3 * coef[:, 3] * cs**2 * sn
        + coef[:, 2] * (cs**3 - 2 * cs * sn**2)
        + coef[:, 1] * (2 * cs**2 * sn - sn**3)
        + 3 * coef[:, 0] * sn**2 * cs
    )
    size = np.max(np.abs(coef), axis=-1)
    assert np.all(np.abs(P) < 1e-9 * size)
    assert np.all(np.abs(dP) < 1e-9 * size)
    # ... and the partner is the point itself on Gamma.
    np.testing.assert_allclose(m.deltas(partners, m.critical_r(partners)), pts, atol=1e-9 * (1 + scale))


@given(geometries(), SEEDS)
def test_characteristic_curves_are_where_lines_leave_c(m, seed):
    """Along L_psi (fixed psi, r varying) Phi leaves C exactly at c_-(psi) and c_+(psi): the number of
    real solutions of the direct kinematics jumps from 3 to 1 there and nowhere else."""
    rng = np.random.default_rng(seed)
    psi = rng.uniform(-np.pi / 2, np.pi / 2, 3)
    for p in psi:
        lo, hi = m.characteristic_r(p)
        rg = m.critical_r(p)
        assert lo <= rg + 1e-12 and rg <= hi + 1e-12
        width = hi - lo
        r = np.linspace(lo - 0.5 * width, hi + 0.5 * width, 1501)
        count = solution_count(m, m.deltas(p, r))
        change = np.flatnonzero(np.diff(count) != 0)
        step = r[1] - r[0]
        # transitions within a grid step of lo and hi, none elsewhere (at the tangency r_Gamma the
        # line touches C: the solver may see the double root there, on one sample).
        for i in change:
            assert min(abs(r[i] - lo), abs(r[i] - hi), abs(r[i] - rg)) <= 2 * step
        assert np.any(np.abs(r[change] - lo) <= 2 * step) or abs(lo - rg) < 2 * step
        assert np.any(np.abs(r[change] - hi) <= 2 * step) or abs(hi - rg) < 2 * step
        inner = (r > lo + 2 * step) & (r < hi - 2 * step) & (np.abs(r - rg) > 2 * step)
        outer = (r < lo - 2 * step) | (r > hi + 2 * step)
        assert np.all(count[outer] == 1)
        assume(np.any(inner))
        assert np.all(count[inner] == 3)


def test_characteristic_curves_paper_example(example):
    """b = h = 1, d = 0: c = (cos psi + sin psi)/4 +- sqrt(2)/4 (Section V's formula), touching Gamma at
    the cusps; the chord half-width is constant."""
    psi = np.linspace(0, 2 * np.pi, 9)
    c = example.characteristic_r(psi)
    base = (np.cos(psi) + np.sin(psi)) / 4
    np.testing.assert_allclose(c, np.stack([base - np.sqrt(2) / 4, base + np.sqrt(2) / 4], -1), atol=1e-15)
    cusps = np.concatenate([example.cusp_angles(), example.cusp_angles() + np.pi])
    c = example.characteristic_r(cusps)
    touch = np.min(np.abs(c - example.critical_r(cusps)[:, None]), axis=1)
    np.testing.assert_allclose(touch, 0, atol=1e-12)


@given(geometries())
def test_characteristic_symmetry_and_touching(m):
    """c_+(psi + pi) = -c_-(psi); each curve touches Gamma at three of the six cusp angles in [0, 2 pi)."""
    psi = np.linspace(-np.pi, np.pi, 41)
    np.testing.assert_allclose(
        m.characteristic_r(psi + np.pi)[:, 1], -m.characteristic_r(psi)[:, 0], atol=1e-12
    )
    cusps = np.concatenate([m.cusp_angles(), m.cusp_angles() + np.pi])
    gap = m.characteristic_r(cusps) - m.critical_r(cusps)[:, None]
    scale = 1 + np.max(np.abs(gap))
    touches = np.abs(gap) < 1e-9 * scale
    assert touches.sum(axis=0).tolist() == [3, 3]


# -------------------------------------------------------------------- arcs
def test_arc_label_convention(example):
    """Cusps ascending in [-pi/2, pi/2): arc k from cusp k to cusp k + 1, cusp 4 = cusp 1 + pi."""
    cusps = example.cusp_angles()
    np.testing.assert_allclose(cusps, [-5 * np.pi / 12, -np.pi / 12, np.pi / 4], atol=1e-12)
    eps = 1e-6
    assert am.arc_label(example, cusps + eps).tolist() == [1, 2, 3]
    assert am.arc_label(example, cusps - eps).tolist() == [3, 1, 2]
    assert am.arc_label(example, cusps[0] + np.pi + eps) == 1  # only psi mod pi matters
    psi = np.linspace(-3, 3, 101)
    assert np.array_equal(am.arc_label(example, psi), am.arc_label(example, psi + np.pi))


@given(geometries())
def test_arc_midpoints_are_on_their_arcs(m):
    psi, points, normals = am.arc_midpoints(m)
    assert am.arc_label(m, psi).tolist() == [1, 2, 3]
    dist, par = nearest_on_c(m, points, 20001)
    assert am.arc_label(m, par).tolist() == [1, 2, 3]
    # The ray from the centre through the middle of an arc crosses C there (star-shaped C).
    o = am.deltoid_center(m)
    assert not np.any(am.inside_deltoid(m, o + 1.05 * (points - o)))
    assert np.all(am.inside_deltoid(m, o + 0.95 * (points - o)))
    assert np.all(np.sum(normals * (points - o), axis=1) > 0)
    np.testing.assert_allclose(np.linalg.norm(normals, axis=1), 1.0)


@given(geometries(), SEEDS)
@example(Manipulator(1.0, 4.0, 0.0507812), 0)  # issue 14: r ~ -15,904 there
def test_inside_deltoid_agrees_with_solution_count(m, seed):
    """Inside C: 3 real solutions (psi, r) of Phi = delta; outside: 1 (Section III-A)."""
    pts = random_joint_points(m, np.random.default_rng(seed), 400)
    count = solution_count(m, pts)
    inside = am.inside_deltoid(m, pts)
    assert np.all(count[inside] == 3) and np.all(count[~inside] == 1)


def test_deltoid_is_star_shaped_about_its_centre():
    """The planner relies on it: the polar angle about the centre is monotone along C."""
    for m in (
        Manipulator(1, 0, 1),
        Manipulator(1.3, 0.4, -0.7),
        Manipulator(0.4, 3.5, 0.05),
        Manipulator(3, -2.5, 2),
    ):
        C = m.deltoid(20001)
        o = am.deltoid_center(m)
        ang = np.unwrap(np.arctan2(C[:, 1] - o[1], C[:, 0] - o[0]))
        d = np.diff(ang)
        assert np.all(d > 0) or np.all(d < 0)
        assert abs(abs(ang[-1] - ang[0]) - 2 * np.pi) < 1e-9


# ------------------------------------------------------------------ aspects
@given(geometries(), SEEDS)
def test_aspects_are_the_sides_of_gamma_for_positive_g(m, seed):
    """With g > 0 and psi over a full turn, the aspects are r < r_Gamma(psi) and r > r_Gamma(psi)
    (sign(h) for the first), and the identification (psi + pi, -r, -g) keeps the aspect."""
    rng = np.random.default_rng(seed)
    psi = rng.uniform(0, 2 * np.pi, 500)
    r = m.critical_r(psi) + rng.choice([-1, 1], 500) * rng.uniform(0.01, 2, 500)
    g = rng.uniform(0.01, 2, 500)
    asp = m.aspect(psi, r, g)
    expected = np.where(r < m.critical_r(psi), 1, -1) * np.sign(m.h)
    assert np.array_equal(asp, expected)
    assert np.array_equal(m.aspect(psi + np.pi, -r, -g), asp)
    assert np.array_equal(m.aspect(*canonical_pose(psi, r, g)), asp)


@given(geometries(), SEEDS)
@example(Manipulator(1.0, 4.0, 0.0507812), 0)  # issue 14: r ~ -15,904 there
def test_direct_kinematics_split_by_aspect_and_label(m, seed):
    """Section V: inside C, each aspect holds three solutions of the DKP, with labels 1, 2, 3; outside C,
    one, with label 0 (checked on the package's direct kinematics at random joint points)."""
    rng = np.random.default_rng(seed)
    delta = random_joint_points(m, rng, 300)
    rho1 = big_rho1(m, delta)
    rho = np.stack([rho1, rho1 + 4 * delta[:, 0], rho1 + 4 * delta[:, 1]], axis=-1)
    sols = m.direct_kinematics(rho)
    valid = ~np.isnan(sols[..., 0])
    inside = am.inside_deltoid(m, delta)
    assert np.all(np.abs(np.where(valid, sols[..., 1], 0.0)) <= 1.001 * r_bound(m, delta)[:, None])
    assert np.all(valid.sum(axis=1) == np.where(inside, 6, 2))
    s = np.where(valid[..., None], sols, 1.0)
    labels = m.assembly_mode_label(s[..., 0], s[..., 1], s[..., 2])
    aspects = m.aspect(s[..., 0], s[..., 1], s[..., 2])
    for a in (1, -1):
        found = np.sort(np.where(valid & (aspects == a), labels, -1), axis=1)
        want = np.where(inside[:, None], [-1, -1, -1, 1, 2, 3], [-1, -1, -1, -1, -1, 0])
        assert np.array_equal(found, want)


# ------------------------------------------------------------------- labels
@pytest.mark.parametrize(
    "geometry", [(1.0, 0.0, 1.0), (1.3, 0.4, -0.7), (0.8, 2.0, 0.5), (2.0, -1.0, 0.3), (0.5, 0.25, 2.0)]
)
def test_label_is_the_arc_of_escape(geometry):
    """Brute force of the definition: from a pose inside C, continue it along delta -> centre of C ->
    out through the middle of arc j. It reaches the outside without meeting a singularity exactly
    for j = its label (for the other arcs it runs into the fold Gamma); outside, it is the label-0
    solution, the unique one of its aspect."""
    m = Manipulator(*geometry)
    rng = np.random.default_rng(7)
    o = am.deltoid_center(m)
    _, mids, _ = am.arc_midpoints(m)
    tested = 0
    while tested < 4:
        psi = rng.uniform(0, 2 * np.pi)
        lo, hi = m.characteristic_r(psi)
        rg = m.critical_r(psi)
        r = rng.uniform(lo, hi)
        if abs(r - rg) < 0.1 * (hi - lo) or min(r - lo, hi - r) < 0.05 * (hi - lo):
            continue
        g = rng.uniform(0.2, 1.0) * rng.choice([-1, 1])
        label = m.assembly_mode_label(psi, r, g)
        assert label in (1, 2, 3)
        # work with the representative g > 0
        p, q = (psi + np.pi, -r) if g < 0 else (psi, r)
        delta = m.deltas(p, q)
        escaped = []
        for j in (1, 2, 3):
            out = o + 1.3 * (mids[j - 1] - o)
            ok, pe, qe, closest = continue_psi_r(m, p, q, [delta, o, out])
            if ok and closest > 1e-3:
                escaped.append(j)
                assert m.assembly_mode_label(pe, qe, 0.5) == 0
                # the unique solution of the aspect at that point
                assert not am.inside_deltoid(m, m.deltas(pe, qe))
        assert escaped == [label]
        tested += 1


@given(geometries(), SEEDS)
def test_label_is_constant_off_the_characteristic_surfaces(m, seed):
    """Along short segments in the (psi, r) plane (g fixed) that cross neither Gamma nor a
    characteristic curve, the label does not change."""
    rng = np.random.default_rng(seed)
    psi0 = rng.uniform(0, 2 * np.pi, 200)
    lo, hi = m.characteristic_r(psi0).T
    r0 = rng.uniform(lo - 0.3 * (hi - lo), hi + 0.3 * (hi - lo))
    t = np.linspace(0, 1, 41)[:, None]
    psi = psi0 + 0.05 * t
    r = r0 + 0.02 * (hi - lo) * t
    c = m.characteristic_r(psi)
    side = np.sign(np.stack([r - c[..., 0], r - c[..., 1], r - m.critical_r(psi)], axis=-1))
    clean = np.all(side == side[:1], axis=(0, 2)) & np.all(side != 0, axis=(0, 2))
    labels = m.assembly_mode_label(psi, r, 0.3)
    assert np.all(labels[:, clean] == labels[:1, clean])


@given(geometries(), SEEDS)
def test_label_vectorised_and_invariant(m, seed):
    rng = np.random.default_rng(seed)
    psi = rng.uniform(-np.pi, np.pi, (4, 5))
    r = rng.uniform(-2, 2, (4, 5))
    g = rng.uniform(0.1, 1, (4, 5)) * rng.choice([-1, 1], (4, 5))
    assume(np.all(np.abs(r - m.critical_r(psi)) > 1e-6))
    labels = m.assembly_mode_label(psi, r, g)
    assert labels.shape == (4, 5) and labels.dtype.kind == "i"
    assert np.array_equal(labels, m.assembly_mode_label(psi + np.pi, -r, -g))
    assert np.array_equal(labels, m.assembly_mode_label(psi + 2 * np.pi, r, g))
    assert labels[1, 2] == m.assembly_mode_label(psi[1, 2], r[1, 2], g[1, 2])
    assert isinstance(m.assembly_mode_label(psi[1, 2], r[1, 2], g[1, 2]), int)


def test_label_of_paper_goal_and_singular_poses(example):
    """The paper's goal (psi = pi/4, r = 1.1, g = 0.4) is labelled 0; singular poses are refused."""
    assert example.assembly_mode_label(np.pi / 4, 1.1, 0.4) == 0
    with pytest.raises(ValueError, match="singular"):
        example.assembly_mode_label(0.3, 0.5, 0.0)
    with pytest.raises(ValueError, match="singular"):
        example.assembly_mode_label(0.3, float(example.critical_r(0.3)), 0.4)
    with pytest.raises(ValueError, match="psi"):
        example.assembly_mode_label(np.nan, 0.1, 0.4)


# ------------------------------------------------------------ figure helpers
@given(geometries())
def test_psi_r_label_positions(m):
    """Each label written in the (psi, r) plane (Figure 9) is the label of the pose there."""
    pos = am.psi_r_label_positions(m)
    assert sorted((a, k) for _, _, k, a in pos) == sorted((a, k) for a in (1, -1) for k in range(4))
    for psi, r, label, aspect in pos:
        assert 0 <= psi <= 2 * np.pi
        assert m.assembly_mode_label(psi, r, 0.4) == label
        assert m.aspect(psi, r, 0.4) == aspect


def test_nu_section_label_positions(example):
    """Figure 8: arc labels sit just outside their arcs; label 0 is outside C where the label-0
    solution exists at nu = 8 (g real)."""
    pos = am.nu_section_label_positions(example, 8.0)
    assert sorted(pos) == [0, 1, 2, 3]
    pts = np.array([pos[k] for k in (1, 2, 3)])
    assert not np.any(am.inside_deltoid(example, pts))
    _, par = nearest_on_c(example, pts, 20001)
    assert am.arc_label(example, par).tolist() == [1, 2, 3]
    d0 = np.array(pos[0])
    assert not am.inside_deltoid(example, d0)
    rho1 = (8.0 - 4 * d0.sum()) / 3
    sols = example.direct_kinematics([rho1, rho1 + 4 * d0[0], rho1 + 4 * d0[1]])
    assert np.sum(~np.isnan(sols[:, 0])) == 2


@given(geometries())
def test_the_kept_aspect_regions_are_the_computed_ones(m):
    """aspect_regions keeps its answers by geometry: the same as computed anew, new dicts each call
    (changing one does not change the next), and a bounded number kept."""
    first = am.aspect_regions(m)
    assert first == list(am._regions_of(m))
    first[0]["label"] = 99
    first[1]["psi_range"] = None
    assert am.aspect_regions(m) == list(am._regions_of(m))
    assert len(am._REGIONS_KEPT) <= am._REGIONS_KEEP


@given(geometries())
def test_aspect_regions_partition_each_aspect(m):
    """In each aspect (g > 0), the band between Gamma and its characteristic curve is cut at three
    cusp angles, 2 pi / 3 apart (equation (14)), into the regions of labels 1, 2, 3."""
    regions = am.aspect_regions(m)
    assert len(regions) == 6
    for aspect in (1, -1):
        mine = [reg for reg in regions if reg["aspect"] == aspect]
        assert sorted(reg["label"] for reg in mine) == [1, 2, 3]
        widths = [reg["psi_range"][1] - reg["psi_range"][0] for reg in mine]
        np.testing.assert_allclose(widths, 2 * np.pi / 3, atol=1e-9)
        for reg in mine:
            psi = np.linspace(*reg["psi_range"], 9)[1:-1]
            col = 0 if reg["side"] == "below" else 1
            r = 0.5 * (m.critical_r(psi) + m.characteristic_r(psi)[:, col])
            assert np.all(m.aspect(psi, r, 0.5) == aspect)
            assert np.all(m.assembly_mode_label(psi, r, 0.5) == reg["label"])


# ------------------------------------------------------------- one pose, one joint point
@pytest.mark.parametrize("aspect", [-1, 1])
@pytest.mark.parametrize("label", [0, 1, 2, 3])
def test_start_with_label(aspect, label):
    m = paper_example()
    pose = start_with_label(m, aspect, label)
    assert m.aspect(*pose) == aspect
    assert m.assembly_mode_label(*pose) == label


def test_start_with_label_is_the_papers_start():
    m = paper_example()
    np.testing.assert_allclose(start_with_label(m, m.aspect(*example_goal()), 3), example_start(m))
    with pytest.raises(ValueError, match="label"):
        start_with_label(m, 1, 4)
    with pytest.raises(ValueError, match="aspect"):
        start_with_label(m, 0, 1)


@given(geometries(), SEEDS)
def test_classified_solutions_by_brute_force(m, seed):
    """Every solution has the joint point's leg lengths, the DK's count of distinct poses, and
    the classification of each pose; a regular joint point has distinct (aspect, label) pairs."""
    rng = np.random.default_rng(seed)
    pose = (rng.uniform(-np.pi / 2, np.pi / 2), rng.uniform(-2, 2), rng.uniform(0.2, 2))
    rho_sq = m.leg_lengths_squared(*pose)
    sols = am.classified_solutions(m, rho_sq)
    dk = m.direct_kinematics(rho_sq)
    assert len(sols) == np.sum(np.isfinite(dk[:, 0]))  # g = 0 is avoided: no doubled pose
    assert any(np.max(np.abs(np.array(s["pose"]) - canonical_pose(*pose))) < 1e-6 for s in sols)
    for s in sols:
        np.testing.assert_allclose(m.leg_lengths_squared(*s["pose"]), rho_sq, atol=1e-8 * (1 + rho_sq.max()))
        assert {k: s[k] for k in ("aspect", "label", "singular")} == am.classify_pose(m, s["pose"])
    if all(s["singular"] is None for s in sols):
        pairs = [(s["aspect"], s["label"]) for s in sols]
        assert len(set(pairs)) == len(pairs)


def test_classified_solutions_on_sigma2_and_sigma1(example):
    # On Sigma_2 (g = 0) the DK returns each pose twice: kept once, and singular.
    rho_sq = example.leg_lengths_squared(0.3, 0.8, 0.0)
    sols = am.classified_solutions(example, rho_sq)
    assert len(sols) == np.sum(np.isfinite(example.direct_kinematics(rho_sq)[:, 0])) // 2
    assert [s["singular"] for s in sols] == ["Sigma2"] * len(sols)
    # Over a point of C, the double root is a pose on Sigma_1, with no aspect and no label.
    rho_sq = example.leg_lengths_squared(0.3, float(example.critical_r(0.3)), 0.5)
    on = [s for s in am.classified_solutions(example, rho_sq) if s["singular"] == "Sigma1"]
    assert on and all(s["aspect"] is None and s["label"] is None for s in on)


def test_classify_pose_of_the_goal(example):
    assert am.classify_pose(example, GOAL_POSE) == {"aspect": -1, "label": 0, "singular": None}
    assert am.classify_pose(example, (0.3, 0.2, 0.0))["singular"] == "Sigma2"
    with pytest.raises(ValueError, match="pose must"):
        am.classify_pose(example, [0.1, 0.2])


def test_require_regular(example):
    am.require_regular(example, "goal", GOAL_POSE)
    with pytest.raises(ValueError, match="start pose is singular.*Σ2"):
        am.require_regular(example, "start", (0.3, 0.2, 0.0))
    with pytest.raises(ValueError, match="goal pose is singular.*Σ1"):
        am.require_regular(example, "goal", (0.3, float(example.critical_r(0.3)), 0.4))
    psi = 0.3
    on_char = (psi, float(am.characteristic_r(example, psi)[1]), 0.4)
    with pytest.raises(ValueError, match="start pose is on a characteristic surface"):
        am.require_regular(example, "start", on_char)
    # the same pose in its other representative (psi + pi, -r, -g)
    with pytest.raises(ValueError, match="characteristic surface"):
        am.require_regular(example, "start", (psi + np.pi, -on_char[1], -0.4))


def test_pose_values_are_the_papers(example):
    v = am.pose_values(example, GOAL_POSE)
    # Section V: rho_1 ~ 2.34, rho_2 = rho_3 ~ 1.12, nu ~ 7.99, delta ~ (-1.06, -1.06), label 0.
    np.testing.assert_allclose(v["rho"], [2.34, 1.12, 1.12], atol=0.005)
    assert v["nu"] == pytest.approx(7.99, abs=0.005)
    np.testing.assert_allclose(v["delta"], [-1.06, -1.06], atol=0.005)
    assert v["label"] == 0 and v["aspect"] == -1


def test_deltoid_discriminant_unchecked_is_deltoid_discriminant():
    m = paper_example()
    rng = np.random.default_rng(19)
    delta = rng.uniform(-3, 3, (200, 2))
    np.testing.assert_array_equal(
        am.deltoid_discriminant_unchecked(m, delta), am.deltoid_discriminant(m, delta)
    )
    # its sign is the count of real roots of (9): positive exactly where the direct kinematics has 3 (psi, r)
    psis, _ = m.psi_r_solutions(delta[:, 0], delta[:, 1])
    three = np.all(np.isfinite(psis), axis=0)
    disc = am.deltoid_discriminant_unchecked(m, delta)
    np.testing.assert_array_equal(disc > 0, three)


# ------------------------------------------------------------- checks of Section V's description
def _characteristic_discriminant_at(m, psi, r):
    """The discriminant of (9) at Phi(psi, r), over (sum |a_k|)^4 as characteristic_discriminant."""
    cubic = np.moveaxis(m.cubic_coefficients(*np.moveaxis(m.deltas(psi, r), -1, 0)), -1, 0)
    return am.cubic_discriminant_unchecked(*cubic) / np.sum(np.abs(cubic), axis=0) ** 4


@given(geometries(), st.lists(st.floats(-np.pi, np.pi), min_size=1, max_size=30))
@example(Manipulator(2, 2, 0.05), [0.0])  # b = 2d, thin: the coefficients of (9) cancel (thorough profile)
def test_characteristic_discriminant_vanishes_on_the_curves(m, psi):
    """Zero within the rounding of the curves: the discriminant changes sign across C, so on the
    computed curve it is at most its change over a few roundings of r (r = c_+- rounded by the
    terms of characteristic_r, which cancel for thin triangles: divided by 4|h|), plus the
    evaluation's own rounding, a few dozen eps. A wrong curve fails: its value is not a change."""
    psi = np.asarray(psi, float)
    b, d, h = m.b, abs(m.d), abs(m.h)
    curves = am.characteristic_r(m, psi)
    terms = ((2 * d + b) * h + h * h + b * d + d * d) / (4 * h) + np.abs(curves)
    e_r = 64 * np.finfo(float).eps * terms
    change = np.abs(
        _characteristic_discriminant_at(m, psi[..., None], curves + e_r)
        - _characteristic_discriminant_at(m, psi[..., None], curves - e_r)
    )
    found = np.abs(am.characteristic_discriminant(m, psi))
    assert np.all(found <= change + 1e3 * np.finfo(float).eps)


def test_characteristic_discriminant_sees_a_wrong_curve(monkeypatch):
    m = paper_example()
    psi = np.linspace(-1.4, 1.4, 50)
    right = am.characteristic_r
    monkeypatch.setattr(am, "characteristic_r", lambda m, psi: right(m, psi) + 0.05)
    assert np.max(np.abs(am.characteristic_discriminant(m, psi))) > 1e-6


def _section_grid(m, nu, n=41):
    """Points of the section nu in the positive orthant, 0.02 away from C (where solutions coincide)."""
    x, y = np.meshgrid(np.linspace(-1.6, 2.2, n), np.linspace(-1.6, 2.2, n))
    delta = np.column_stack([x.ravel(), y.ravel()])
    keep = (joint_from_nu_delta(nu, delta) > 0).all(axis=1)
    curve = m.deltoid(2001)
    keep &= np.min(np.linalg.norm(delta[:, None] - curve[None], axis=-1), axis=1) > 0.02
    return delta[keep]


def test_section_label_counts_on_c_says_so():
    """A point of a section on C to rounding (found by the helper labelscale: the direct
    kinematics returns the double root on Sigma_1, det J = 0 in floating point): a ValueError
    naming delta and the rule, not the aspect's "pose is singular"; the points 1e-6 of the
    manipulator's size from it on either side of C are counted, with Section V's labels."""
    m = Manipulator(2.765396480690397, 1.32908986352603, -2.2635702185130966)
    nu, delta = 44.98372814398823, np.array([-4.775713043871029, -4.695318861857296])
    with pytest.raises(ValueError, match="delta must give points off C"):
        am.section_label_counts(m, nu, delta[None])
    near = [delta * (1 + step * m.size / np.hypot(*delta)) for step in (-1e-6, 1e-6)]
    assert am.inside_deltoid(m, np.array(near)).tolist() in ([True, False], [False, True])
    assert np.all(am.labels_as_described(m, nu, np.array(near)))  # Section V's labels on both sides


def test_section_label_counts_against_classified_solutions():
    """The vectorised counts against the per-point classification of the package."""
    m = paper_example()
    delta = _section_grid(m, 8.0, n=15)
    counts = am.section_label_counts(m, 8.0, delta)
    for point, row in zip(delta, counts, strict=True):
        expected = np.zeros((2, 4), int)
        for sol in am.classified_solutions(m, joint_from_nu_delta(8.0, point)):
            if sol["singular"] is None:
                expected[0 if sol["aspect"] > 0 else 1, sol["label"]] += 1
        np.testing.assert_array_equal(row, expected)
    with pytest.raises(ValueError, match="delta must give joint points"):
        am.section_label_counts(m, 8.0, [[5.0, 5.0]])


def test_labels_as_described_on_the_paper_section(monkeypatch):
    """Section V's description holds at every grid point of nu = 8; a wrong labelling breaks it inside C."""
    m = paper_example()
    delta = _section_grid(m, 8.0)
    inside = am.inside_deltoid(m, delta)
    assert inside.any() and (~inside).any()
    assert am.labels_as_described(m, 8.0, delta).all()
    monkeypatch.setattr(am, "assembly_mode_label", lambda m, psi, r, g: np.zeros(np.shape(psi), int))
    wrong = am.labels_as_described(m, 8.0, delta)
    assert not wrong[inside].any() and wrong[~inside].all()


def test_characteristic_discriminant_docstring_figure():
    """The docstring's figure: about 2e3 units of rounding at (2, 2, 0.05), psi = 0 (b = 2d, thin)."""
    units = (
        np.max(np.abs(am.characteristic_discriminant(Manipulator(2, 2, 0.05), [0.0]))) / np.finfo(float).eps
    )
    assert 1e3 < units < 4e3


# ------------------------------------------------------------- a change of unit changes no verdict
UNITS = (1e-4, 1e4)  # the manipulator (kb, kd, kh) and its poses (psi, kr, kg): lengths times k
# powers of two, so that scaling rounds nothing (with 1e-4 and 1e4 a thorough run of the start_with_label
# test differed by 1.4e-13, relative, at its @example: the inputs' rounding)
EXACT_UNITS = (2.0**-13, 2.0**13)


def scaled(m, k):
    return Manipulator(k * m.b, k * m.d, k * m.h)


def singular_tol(m):
    """SINGULAR_TOL times the manipulator's size max(b, |d|, |h|) (as strokes.py uses it)."""
    return SINGULAR_TOL * max(m.b, abs(m.d), abs(m.h))


def off_the_surfaces(m, pose, tolerances):
    """Whether the pose is farther than ``tolerances`` singular tolerances from Sigma_2, Sigma_1 and
    the characteristic curves (so that its own verdicts are not at a tolerance's edge)."""
    psi, r, g = pose
    gaps = [abs(g), abs(r - float(m.critical_r(psi))), *np.abs(am.characteristic_r(m, psi) - r)]
    return min(gaps) > tolerances * singular_tol(m)


def near_singular_poses(m, pose, factor):
    """The pose, and poses ``factor`` singular tolerances (:func:`singular_tol`) from Sigma_2, from
    Sigma_1 and from a characteristic curve."""
    psi, r, g = pose
    tol = singular_tol(m)
    side = 1.0 if g >= 0 else -1.0
    return np.array(
        [
            pose,
            (psi, r, side * factor * tol),
            (psi, float(m.critical_r(psi)) + factor * tol, g),
            (psi, float(am.characteristic_r(m, psi)[0]) + factor * tol, g),
        ]
    )


def regular_verdict(m, pose):
    """None if require_regular accepts the pose, else the type of the exception it raises."""
    try:
        return am.require_regular(m, "pose", pose)
    except ValueError as exc:
        return type(exc)


@given(geometries(), poses(), st.sampled_from([0.03, 0.3, 3.0, 30.0]))
def test_classifications_do_not_change_with_the_unit(m, pose, factor):
    """classify_pose, require_regular and classified_solutions of the manipulator and poses scaled by
    k = 1e-4 and 1e4 are those at k = 1 (the poses' distances to the singular surfaces scale with k),
    at poses 0.03 to 30 singular tolerances from Sigma_2, Sigma_1 and a characteristic curve.
    The factors stay away from 1 by a factor 3 or more: the distances are computed to rounding
    (eps |r| at most, 1e-6 of the tolerance), so each verdict is the same at every scale."""
    assume(off_the_surfaces(m, pose, 1000.0))
    for k in UNITS:
        mk, unit = scaled(m, k), np.array([1.0, k, k])
        for p in near_singular_poses(m, pose, factor):
            assert am.classify_pose(mk, p * unit) == am.classify_pose(m, p), (k, p)
            assert regular_verdict(mk, p * unit) == regular_verdict(m, p), (k, p)
        # the joint points of the first two (Sigma_2 is g = 0 only: their (delta2, delta3) is the
        # random pose's, off C): the same solutions, in number, aspect, label and singularity.
        # Where the legs' rounding moves g by more than a tenth of itself (pose_resolution: a g
        # near sqrt(eps) of the lengths, or a pose next to Sigma_1 too), the two copies +-g are
        # merged or not as rounding has it: not asked
        for p in near_singular_poses(m, pose, factor)[:2]:
            rho_sq = m.leg_lengths_squared(*p)
            if not pose_resolution(m, p) <= 0.1:
                continue
            # as sets: next to psi = +-pi/2 rounding may wrap a solution to the other end (and
            # flip its g), which changes the order of the direct kinematics, not the solutions
            here = sorted(
                repr((s["aspect"], s["label"], s["singular"])) for s in am.classified_solutions(m, rho_sq)
            )
            there = am.classified_solutions(mk, rho_sq * k * k)
            assert sorted(repr((s["aspect"], s["label"], s["singular"])) for s in there) == here, (k, p)


@given(geometries(), poses(), st.sampled_from([0.03, 0.3, 3.0, 30.0]))
# the thorough profile's case: at k = 1e4 the cubic's roots t = 0, -1, -2 came out -1, -1, -2
# (test_kinematics' roots in arithmetic progression)
@example(Manipulator(1.0, 1.1125369292536007e-308, -2.9999999999999996), (0.0, 1.0, 1.0), 3.0)
def test_section_label_counts_do_not_change_with_the_unit(m, pose, factor):
    """The counts of section_label_counts at the joint point of a pose ``factor`` singular
    tolerances from Sigma_2 (a |g| below one is not counted) are those at k = 1 for k = 1e-4, 1e4
    (which round the inputs: the verdicts are far enough from their tolerances) and for k = 2^-13,
    2^13 (exact: every rounding is the same, so a count that changed would be an absolute
    constant in the computation, whatever the distance to a tolerance)."""
    note(f"geometry {(m.b, m.d, m.h)!r}, pose {tuple(map(float, pose))!r}")  # full precision
    assume(off_the_surfaces(m, pose, 1000.0))
    p = near_singular_poses(m, pose, factor)[1]
    rho_sq = m.leg_lengths_squared(*p)
    # g resolved by the legs (as in the test above), and every leg's square by (nu, delta)
    assume(pose_resolution(m, p) <= 0.1 and np.min(rho_sq) > 1000 * np.finfo(float).eps * np.sum(rho_sq))
    nu, delta = nu_delta_from_joint(rho_sq)
    nu = float(nu)
    here = am.section_label_counts(m, nu, delta[None])
    for k in (*UNITS, *EXACT_UNITS):
        np.testing.assert_array_equal(
            am.section_label_counts(scaled(m, k), nu * k * k, delta[None] * k * k), here, err_msg=f"k = {k!r}"
        )


@given(geometries(), st.sampled_from([-1, 1]), st.sampled_from([0, 1, 2, 3]), st.floats(0.0, 20.0))
@example(Manipulator(3.0, 3.0, 0.0546875), -1, 0, 0.0)
def test_start_with_label_scales_with_the_manipulator(m, aspect, label, level):
    """start_with_label of (kb, kd, kh) at the level k^2 nu is (psi, kr, kg) of that of (b, d, h) at nu,
    for k = 2^-13 and 2^13, nu from 0 (the least g, 0.3 max(b, |d|, |h|), is taken) to 20
    length_scale(m)^2. To rounding: a few units of eps times the lengths (r, and the terms of
    g^2 = (nu - 4(delta2 + delta3))/12 - r^2 over 2 g >= 0.6 max(b, |d|, |h|))."""
    scale, size = am.length_scale(m), max(m.b, abs(m.d), abs(m.h))
    nu = level * scale * scale
    pose = am.start_with_label(m, aspect, label, nu)
    lengths = scale + abs(pose[1]) + abs(pose[2])
    tol = 64 * np.finfo(float).eps * lengths * (1.0 + lengths / size)
    for k in EXACT_UNITS:
        there = am.start_with_label(scaled(m, k), aspect, label, nu * k * k) / [1.0, k, k]
        np.testing.assert_allclose(there[0], pose[0], rtol=0, atol=tol / scale)
        np.testing.assert_allclose(there[1:], pose[1:], rtol=0, atol=tol)
