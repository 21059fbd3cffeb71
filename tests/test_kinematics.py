"""Section II: leg lengths (4)-(6), deltas (7)-(8) and the direct kinematics (9)-(10)."""

import mpmath as mp
import numpy as np
import pytest
import sympy as sp
from hypothesis import assume, example, given
from hypothesis import strategies as st

from symmetric3rpr import Manipulator, from_rigid_motion
from symmetric3rpr.assembly_modes import classified_solutions, inside_deltoid
from symmetric3rpr.cells import solution_count
from symmetric3rpr.kinematics import EXACT_DISTANCE, real_cubic_roots
from symmetric3rpr.singularities import critical_r, deltoid_normals

from .conftest import fewer_examples, geometries, pose_distance, poses
from .kinematics_support import distance_to_c, exact_solutions, exactly_inside_deltoid

REL = 1e-9


def residual(m, poses_, rho_sq):
    """Relative residual of each returned pose (NaN rows give NaN)."""
    ok = ~np.isnan(poses_[..., 0])
    safe = np.where(ok[..., None], poses_, 0.0)
    rho = m.leg_lengths_squared(safe[..., 0], safe[..., 1], safe[..., 2])
    scale = np.max(np.abs(rho_sq), axis=-1)[..., None] + 1.0
    res = np.max(np.abs(rho - np.asarray(rho_sq)[..., None, :]), axis=-1) / scale
    return np.where(ok, res, np.nan)


# --------------------------------------------------------------- leg lengths
@given(geometries(), poses())
def test_leg_lengths_are_distances(m, pose):
    """rho_i^2 of (4)-(6) equals |A_i B_i|^2 with B_i = S(A_i) built geometrically."""
    B = m.platform(*pose)
    np.testing.assert_allclose(
        m.leg_lengths_squared(*pose), np.sum((B - m.base) ** 2, axis=-1), rtol=1e-12, atol=1e-12
    )


@given(geometries(), poses())
def test_deltas(m, pose):
    rho = m.leg_lengths_squared(*pose)
    np.testing.assert_allclose(m.deltas(pose[0], pose[1]), (rho[1:] - rho[0]) / 4, atol=1e-11)


def test_goal_pose_of_section_v(example):
    """Section V: rho1 ~ 2.34, rho2 = rho3 ~ 1.12 and nu ~ 7.99 for psi = pi/4, r = 1.1, g = 0.4."""
    rho_sq = example.leg_lengths_squared(np.pi / 4, 1.1, 0.4)
    rho = np.sqrt(rho_sq)
    assert rho[0] == pytest.approx(2.34, abs=0.005)
    assert rho[1] == pytest.approx(rho[2], abs=1e-12)
    assert rho[1] == pytest.approx(1.12, abs=0.005)
    assert rho_sq.sum() == pytest.approx(7.99, abs=0.005)


# -------------------------------------------------------- direct kinematics
@given(geometries(), poses())
# the thorough profile's case: on Sigma_1 and Sigma_2 with rho1 = 0, no solution was found
@example(Manipulator(1.0, -1.0, 1.0), (1.5707963267948961, 0.0, 0.0))
def test_direct_kinematics_contains_the_pose(m, pose):
    """The direct kinematics of a pose's leg lengths contains that pose; every solution reproduces them."""
    rho_sq = m.leg_lengths_squared(*pose)
    sols = m.direct_kinematics(rho_sq)
    assert sols.shape == (6, 3)
    res = residual(m, sols, rho_sq)
    assert np.nanmax(res) < REL
    valid = ~np.isnan(sols[:, 0])
    assert valid.sum() % 2 == 0 and 2 <= valid.sum() <= 6
    # NaN rows come last, real solutions have psi in [-pi/2, pi/2)
    assert np.all(valid[: valid.sum()])
    assert np.all((sols[valid, 0] >= -np.pi / 2) & (sols[valid, 0] < np.pi / 2))
    # the pose itself is found, to the conditioning of the problem at the pose (pose_tolerance)
    assert np.nanmin(pose_distance(sols, np.array(pose))) < pose_tolerance(m, pose, rho_sq)


@given(geometries(), st.integers(0, 2**32 - 1))
def test_direct_kinematics_vectorised(m, seed):
    """Shape (..., 3) -> (..., 6, 3), and the same answers as point by point."""
    rng = np.random.default_rng(seed)
    P = np.stack([rng.uniform(-np.pi / 2, np.pi / 2, 12), rng.normal(size=12), rng.normal(size=12)], -1)
    rho = m.leg_lengths_squared(P[:, 0], P[:, 1], P[:, 2]).reshape(3, 4, 3)
    sols = m.direct_kinematics(rho)
    assert sols.shape == (3, 4, 6, 3)
    for idx in np.ndindex(3, 4):
        np.testing.assert_array_equal(sols[idx], m.direct_kinematics(rho[idx]))


def test_large_batch_counts_and_residuals():
    """200,000 random joint points: counts are 2, 4 or 6 and every pose reproduces its leg lengths."""
    m = Manipulator(1.3, 0.4, 0.9)
    rng = np.random.default_rng(7)
    n = 200_000
    rho = rng.uniform(0, 6, size=(n, 3))
    sols = m.direct_kinematics(rho)
    counts = np.sum(~np.isnan(sols[..., 0]), axis=-1)
    assert set(np.unique(counts)) <= {0, 2, 4, 6}
    assert np.nanmax(residual(m, sols, rho)) < REL


def _sympy_solutions(b, d, h, rho_sq):
    """Independent solver: the usual formulation in (x, y, cos phi, sin phi) of the rigid motion.

    B_i = (x, y) + R(phi) p_i with p = (0,0), (b,0), (d,-h) and c^2 + s^2 = 1: four polynomial
    equations with rational coefficients. A lex Groebner basis (sympy) makes the system
    triangular; its real solutions are found by back-substitution with 30-digit roots.
    """
    x, y, c, s = sp.symbols("x y c s")
    R = sp.Matrix([[c, -s], [s, c]])
    A = [sp.Matrix([0, 0]), sp.Matrix([b, 0]), sp.Matrix([d, h])]
    p = [sp.Matrix([0, 0]), sp.Matrix([b, 0]), sp.Matrix([d, -h])]
    X = sp.Matrix([x, y])
    eqs = [sp.expand((X + R * p[i] - A[i]).dot(X + R * p[i] - A[i]) - rho_sq[i]) for i in range(3)]
    eqs.append(c**2 + s**2 - 1)
    basis = sp.groebner(eqs, x, y, c, s, order="lex").exprs
    order = [s, c, y, x]
    partial = [{}]
    for k, var in enumerate(order):
        known = set(order[:k])
        extended = []
        for assign in partial:
            polys = [sp.expand(g.subs(assign)) for g in basis if g.free_symbols <= known | {var}]
            polys = [g for g in polys if g.free_symbols == {var}]
            roots = sp.Poly(polys[0], var).nroots(n=30, maxsteps=200)
            for root in roots:
                if abs(sp.im(root)) > 1e-20:
                    continue
                value = sp.re(root)
                if all(abs(sp.Poly(g, var).eval(value)) < 1e-15 * (1 + abs(value)) ** 6 for g in polys[1:]):
                    extended.append({**assign, var: value})
        partial = extended
    out = [from_rigid_motion(float(sp.atan2(a[s], a[c])), float(a[x]), float(a[y])) for a in partial]
    return np.array(out, dtype=float).reshape(-1, 3)


@pytest.mark.parametrize("seed", range(6))
def test_agrees_with_independent_sympy_solver(seed):
    """Random rational geometries and joint points: same solution set as the (x, y, phi) formulation."""
    rng = np.random.default_rng(100 + seed)
    b = sp.Rational(int(rng.integers(5, 30)), 10)
    d = sp.Rational(int(rng.integers(-20, 40)), 10)
    h = sp.Rational(int(rng.integers(3, 30)), 10) * (1 if seed % 2 else -1)
    m = Manipulator(float(b), float(d), float(h))
    # a joint point of a random pose (so there are solutions) with rational coordinates
    pose = (rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5))
    rho = [sp.Rational(round(v * 1000), 1000) for v in m.leg_lengths_squared(*pose)]
    expected = _sympy_solutions(b, d, h, rho)
    got = m.direct_kinematics(np.array([float(v) for v in rho], dtype=float))
    got = got[~np.isnan(got[:, 0])]
    assert len(got) == len(expected)
    for e in expected:
        assert np.min(pose_distance(got, e)) < 1e-7


# ------------------------------------------------------------- hard cases
@given(
    geometries(),
    st.floats(-3, 3),
    st.floats(0.05, 3),
    st.sampled_from([-np.pi / 2, -np.pi / 2 + 1e-9, np.pi / 2 - 1e-9, np.pi / 2 - 1e-13, 0.0, 1e-12]),
)
def test_psi_at_and_near_half_pi(m, r, g, psi):
    """delta_2 = 0 (psi = +-pi/2), where (9) loses its leading term, and its neighbourhood."""
    rho = m.leg_lengths_squared(psi, r, g)
    sols = m.direct_kinematics(rho)
    assert np.nanmax(residual(m, sols, rho)) < REL
    pose = np.array([np.mod(psi + np.pi / 2, np.pi) - np.pi / 2, r, g])
    assert np.nanmin(pose_distance(sols, pose)) < pose_tolerance(m, (psi, r, g), rho)


def test_psi_half_pi_uses_the_paper_formula(example):
    """At psi = pi/2 the paper gives r = (h^2 - delta3) / (2h)."""
    m = Manipulator(1.0, 0.3, 0.8)
    rho = m.leg_lengths_squared(-np.pi / 2, 0.35, 0.9)
    d3 = (rho[2] - rho[0]) / 4
    sols = m.direct_kinematics(rho)
    row = sols[np.nanargmin(np.abs(np.abs(sols[:, 0]) - np.pi / 2) + np.abs(sols[:, 2] - 0.9))]
    r_paper = (m.h**2 - d3) / (2 * m.h)  # for psi = +pi/2, i.e. -r at psi = -pi/2
    assert row[1] == pytest.approx(-r_paper, abs=1e-12)


def fold_scale(m, psi, rho_sq):
    """How far rounding can move a root of the direct kinematics near the fold Gamma.

    At (psi, r_Gamma(psi)) the jacobian of Phi (equations (7)-(8)) has a kernel v (unit, in the
    (psi, r) plane); along v, Phi leaves C only to second order, by kappa s^2 / 2 with
    kappa = |n . Phi''(v, v)| (n the unit normal of C). delta is known to eta ~ machine eps * max
    rho_i^2 (it is a difference of the rho_i^2), so a root moves by up to sqrt(2 eta / kappa).
    """
    r = float(m.critical_r(psi))
    c, s = np.cos(psi), np.sin(psi)
    a = np.array([m.b * c, m.d * c + m.h * s])  # a2, a3
    da = np.array([-m.b * s, -m.d * s + m.h * c])
    # Phi_i = a_i^2 - 2 a_i r: d/dpsi = 2 a_i' (a_i - r), d/dr = -2 a_i, and a_i'' = -a_i
    jac = np.stack([2 * da * (a - r), -2 * a], axis=-1)
    d_pp, d_pr = 2 * da**2 - 2 * a * (a - r), -2 * da
    v = np.array([jac[0, 1], -jac[0, 0]])
    v /= np.linalg.norm(v)
    assert np.max(np.abs(jac @ v)) <= 1e-9 * np.max(np.abs(jac))  # on Gamma: a kernel
    n = np.array([-a[1], a[0]]) / np.linalg.norm(a)  # the image of jac is spanned by a
    kappa = abs(n @ (d_pp * v[0] ** 2 + 2 * d_pr * v[0] * v[1]))
    eta = np.finfo(float).eps * (1.0 + np.max(rho_sq))
    return np.sqrt(2 * eta / kappa), eta


def pose_tolerance(m, pose, rho_sq):
    """How far the direct kinematics' solution next to ``pose`` may be from it, from the problem.

    delta is known to eta (fold_scale); (psi, r) solve Phi(psi, r) = delta (7)-(8), so they move by
    eta |J| / |det J| where Phi is regular (J its jacobian, det J = 4 b h (r_Gamma - r)) and by at most
    the fold's sqrt(2 eta / kappa) next to Gamma; g^2 = rho1^2 / 4 - r^2 (4) then moves by
    2 |r| e + e^2 + eta, so g by that over |g|, or its square root next to g = 0. Ten times each.
    """
    psi, r, g = (float(v) for v in pose)
    fold, eta = fold_scale(m, psi, rho_sq)
    c, s = np.cos(psi), np.sin(psi)
    a = np.array([m.b * c, m.d * c + m.h * s])
    da = np.array([-m.b * s, -m.d * s + m.h * c])
    jac = np.stack([2 * da * (a - r), -2 * a], axis=-1)
    # subnormal inputs (hypothesis draws 5e-324) make a quotient overflow: inf, the other bound holds
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        det = abs(np.linalg.det(jac))
        e = 10 * min(eta * np.linalg.norm(jac) / det if det > 0 else np.inf, fold)
        dg2 = 2 * abs(r) * e + e * e + eta
        return e + 10 * min(dg2 / abs(g) if g else np.inf, np.sqrt(dg2))


@given(
    geometries(),
    st.floats(-np.pi / 2, np.pi / 2, exclude_max=True),
    st.floats(0.05, 2.0),
    st.sampled_from([1e-4, 1e-6, -1e-6, 1e-8]),
)
# Found by random draws (issue 14): a large r_Gamma on a thin triangle; pairs of roots that rounding
# made complex beyond a fixed limit (the poses were lost), one of them next to a cusp.
@example(Manipulator(3.0, 0.75, 0.0625), 0.75, 0.0625, 1e-8)
@example(
    Manipulator(0.47015023412712953, 3.1254915190449992, -0.05911648331424596),
    -0.4310140050011477,
    1.9553890050884197,
    1e-8,
)
@example(
    Manipulator(0.49187611239636164, -2.0692961788914035, -0.058035323319455594),
    -0.5044978863456884,
    1.1578517314201873,
    -1e-6,
)
def test_near_double_roots(m, psi, g, eps):
    """Poses just off Sigma_1 (r = r_Gamma + eps): the cubic has a near-double root.

    The pose and its near twin across Sigma_1 are found, and every pose reproduces rho_sq.
    """
    r = float(m.critical_r(psi)) + eps
    rho = m.leg_lengths_squared(psi, r, g)
    sols = m.direct_kinematics(rho)
    assert np.nanmax(residual(m, sols, rho)) < REL
    exact = exact_solutions(m, rho)
    if exact["sign"] < 0 and exact["pair_g2"] < 0:
        # The rounded leg lengths lie outside C, and the complex pair that stands for the pose
        # and its twin has a negative g^2 there (far out in r, g^2 is a small difference of large
        # squares): exactly, the pose is no solution of them. Then the count is the exact one.
        assert int(np.sum(~np.isnan(sols[:, 0]))) == exact["count"], (sols, exact)
        return
    # (psi, r) to a few times the fold's conditioning; g from g^2 = rho1^2 / 4 - r^2 (4), whose error
    # 2 |r| e + e^2 + eta gives |dg| <= that / g: thin triangles have a large r_Gamma (issue 14).
    scale, eta = fold_scale(m, psi, rho)
    e = 10 * scale
    tol = e + (e * (2 * abs(r) + e) + eta) / g
    assert np.nanmin(pose_distance(sols, np.array([psi, r, g]))) < tol


# ------------------------------------------- counts next to C, against an exact counter
EPS = np.finfo(float).eps
# offsets along the normal of C, relative to the width of C: 1e-8 to 1e-13, outside and inside
OFFSETS = [side * 10.0**-k for k in range(8, 14) for side in (1.0, -1.0)]
# what the runs saw (printed by a thorough run for the report): points, and the largest distance
# from C of a count that differed from the exact one, in units of eps (w_C + max rho^2)
COUNTED = {"points": 0, "beyond the bound": 0, "within it": 0, "wrong within": 0, "farthest wrong": 0.0}


def _width_of_c(m):
    """The larger side of the bounding box of C (the w_C of EXACT_DISTANCE)."""
    return float(np.max(np.ptp(m.deltoid(3001), axis=0)))


def _check_count_near_c(m, rho):
    """solution_count and direct_kinematics at ``rho`` against the exact counter, as documented:
    exact beyond EXACT_DISTANCE eps (w_C + max rho^2) from C, else never fewer and at most the
    four poses of the complex pair's double root more (where the point is outside C)."""
    exact = exact_solutions(m, rho)
    counted = int(solution_count(m, rho))
    poses_ = m.direct_kinematics(rho)
    assert int(np.sum(np.isfinite(poses_[:, 0]))) == counted
    rounding = EPS * (_width_of_c(m) + float(np.max(rho)))
    # a root whose g^2 is within rounding of 0 is on S2, where the count is not promised
    s2 = [g for g in exact["g2"] if abs(g) <= EXACT_DISTANCE * EPS * float(np.max(rho))]
    allowed = {exact["count"] + 2 * k for k in range(-len(s2), len(s2) + 1)}
    point = np.array([(rho[1] - rho[0]) / 4, (rho[2] - rho[0]) / 4])  # correctly rounded
    distance = distance_to_c(m, point) - 16 * EPS * float(np.max(np.abs(point)))  # a lower bound
    COUNTED["points"] += 1
    # inside_deltoid is exact for the floats as given (its docstring), at every distance
    assert bool(inside_deltoid(m, point)) == bool(exactly_inside_deltoid(m, point)), (m, rho.tolist())
    if distance > EXACT_DISTANCE * rounding:
        COUNTED["beyond the bound"] += 1
        assert counted in allowed, (m, rho.tolist(), exact, distance / rounding)
    else:
        COUNTED["within it"] += 1
        if counted not in allowed:
            COUNTED["wrong within"] += 1
            COUNTED["farthest wrong"] = max(COUNTED["farthest wrong"], distance / rounding)
        more = 4 if exact["sign"] < 0 and exact["pair_g2"] > 0 else 0
        assert counted in allowed | {c + more for c in allowed}, (m, rho.tolist(), exact)


@fewer_examples(4)
@given(geometries(), st.floats(-np.pi / 2, np.pi / 2, exclude_max=True), st.floats(0.05, 3.0))
@example(Manipulator(1.0, 0.0, 1.0), 0.3, 0.7071067811865476)  # the reproducer's double root (issue 20)
@example(Manipulator(0.6704128800046512, 1.1138767476556324, 0.438200971761586), -0.13898462740453266, 1.0)
def test_counts_near_c_against_an_exact_counter(m, psi, g):
    """Counts at joint points 1e-8 to 1e-13 (of the width of C) from C, inside and outside.

    The point of C at the angle psi of Gamma, moved along the normal of C (deltoid_normals), at the
    slice rho1^2 = 4 (r_Gamma^2 + g^2), against exact rational arithmetic on the discriminant of
    (9) and 60-digit roots (kinematics_support). The second example is 1.3e-4 from a cusp, where
    the wedge of C is 1e-11 wide: its outer offsets cross the other arc.
    Thorough profile (HYPOTHESIS_PROFILE=thorough): 502 examples, 6,024 points, 4,742 beyond the
    bound (all exact), 1,282 within it, 9 of them with the pair's four poses more; the farthest
    of those at 304 eps (w_C + max rho^2) from C (COUNTED records it).
    """
    r = float(m.critical_r(psi))
    on_c, normal = m.deltas(psi, r), deltoid_normals(m, psi)
    width = _width_of_c(m)
    rho1 = 4.0 * (r * r + g * g)
    for offset in OFFSETS:
        delta = on_c + offset * width * normal
        _check_count_near_c(m, np.array([rho1, rho1 + 4.0 * delta[0], rho1 + 4.0 * delta[1]]))


def test_phantom_solutions_just_outside_c_are_gone():
    """Issue 20: a joint point 1e-12 outside C had 6 solutions (two roots of (9) that do not exist)."""
    m = Manipulator(1.0, 0.0, 1.0)
    rho = np.array([2.4988410700883907, 3.4505460216263204, 2.0132817338981583])
    assert not inside_deltoid(m, (rho[1:] - rho[0]) / 4)
    assert exact_solutions(m, rho)["count"] == 2
    assert solution_count(m, rho) == 2
    assert np.sum(np.isfinite(m.direct_kinematics(rho)[:, 0])) == 2
    assert len(classified_solutions(m, rho)) == 2


def test_on_sigma2_solutions_are_doubled(example):
    rho = example.leg_lengths_squared(0.3, 0.7, 0.0)
    sols = example.direct_kinematics(rho)
    zero = np.abs(sols[:, 2]) < 1e-7
    assert zero.sum() >= 2


def test_origin_and_outside_joint_space(example):
    # rho = 0: only the pose with B_i = A_i... which is not a glide reflection unless degenerate
    sols = example.direct_kinematics(np.zeros(3))
    assert np.isnan(sols).all() or np.nanmax(residual(example, sols, np.zeros(3))) < REL
    # legs too different for any pose: |rho1 - rho2| > b, no solution at all
    sols = example.direct_kinematics([0.0, 100.0, 0.0])
    assert np.isnan(sols).all()


def test_real_cubic_roots_against_numpy():
    rng = np.random.default_rng(3)
    coef = rng.normal(size=(500, 4))
    ours = real_cubic_roots(*coef.T)
    for row, got in zip(coef, ours, strict=True):
        rts = np.roots(row)
        real = np.sort(rts[np.abs(rts.imag) < 1e-7].real)
        np.testing.assert_allclose(got[: len(real)], real, rtol=1e-7, atol=1e-9)
        assert np.isnan(got[len(real) :]).all()


def test_real_cubic_roots_multiple():
    # (t - 1)^2 (t + 2) and (t - 0.5)^3
    r = real_cubic_roots(1.0, 0.0, -3.0, 2.0)
    np.testing.assert_allclose(r, [-2, 1, 1], atol=1e-7)
    r = real_cubic_roots(1.0, -1.5, 0.75, -0.125)
    np.testing.assert_allclose(r[~np.isnan(r)], 0.5, atol=1e-5)


@pytest.mark.parametrize("r", [1e35, 1e40, 1e45, 1e49])
def test_far_poses_without_an_overflow(r):
    """Legs of 1e70 to 1e98 (accepted: joint points up to MAX_ABS = 1e100): the discriminant's error
    bound overflowed (a RuntimeWarning, an error in the tests; the hostile pass's find). It is inf
    there, and the legs, all equal to rounding, are met by every solution."""
    m = Manipulator(1.0, 0.0, 1.0)
    rho_sq = m.leg_lengths_squared(0.3, r, 0.5)
    sols = m.direct_kinematics(rho_sq)
    sols = sols[~np.isnan(sols[:, 0])]
    assert len(sols) >= 2
    assert np.max(residual(m, sols, rho_sq)) < REL


def test_poses_on_sigma1_and_sigma2_are_found():
    """Poses (psi, r_Gamma(psi), 0), on both singular surfaces: the root of (9) is double there,
    so r comes out off by far more than rounding (7e-11 in one case) and g^2 = rho1^2/4 - r^2 by
    more than its tolerance below 0; 1 of these 2,000 poses was not found, and the thorough
    profile's pose with rho1 = 0 neither. Now refined onto S2 (g = 0) on the legs: each is found
    with psi and r within 1e-6 (the other root found instead was 6e-4 away), to the problem's
    conditioning (pose_tolerance: g to the square root of the rounding of g^2), and every
    solution meets the legs."""
    rng = np.random.default_rng(0)
    for _ in range(2000):
        m = Manipulator(rng.uniform(0.3, 3), rng.uniform(-3, 3), rng.uniform(0.3, 3))
        psi = rng.uniform(-1.5, 1.5)
        pose = np.array([psi, float(critical_r(m, psi)), 0.0])
        rho_sq = m.leg_lengths_squared(*pose)
        sols = m.direct_kinematics(rho_sq)
        sols = sols[~np.isnan(sols[:, 0])]
        # psi and r to the fold's square root of rounding (about 1e-8 here), g to its own (1e-6)
        flat = np.stack([sols[:, 0], sols[:, 1], 0.0 * sols[:, 2]], -1)
        assert np.min(pose_distance(flat, pose)) < 1e-6
        assert np.min(pose_distance(sols, pose)) < pose_tolerance(m, pose, rho_sq)
        assert np.max(residual(m, sols, rho_sq)) < REL


def test_the_six_solutions_of_the_example_to_rounding():
    """The example's six solutions at rho^2 = (4, 3, 3), psi = pi/12, pi/4, 5 pi/12 exactly (the
    docstring of direct_kinematics): to rounding. The blend of the three-root case with Cardano's
    one-root formula (test below) had them 1.1e-12 off in psi, the legs 2.6e-12."""
    m = Manipulator(1.0, 0.0, 1.0)
    sols = m.direct_kinematics([4.0, 3.0, 3.0])
    exact = np.repeat([np.pi / 12, np.pi / 4, 5 * np.pi / 12], 2)
    eps = np.finfo(float).eps
    assert np.max(np.abs(sols[:, 0] - exact)) <= 4 * eps
    assert np.max(np.abs(m.leg_lengths_squared(*sols.T) - [4.0, 3.0, 3.0])) <= 8 * eps * 4.0


@pytest.mark.parametrize("tiny", [7.4e-309, 1e-300, 1e-200, 1e-100, 1e-50, 1e-30, 1e-20])
@pytest.mark.parametrize("lead", [1.0, 3.0, 3e12])
def test_real_cubic_roots_in_arithmetic_progression(lead, tiny):
    """Roots -2, -1 and about 0 (lead (t^3 + 3t^2 + 2t) - lead tiny): the depressed cubic's Q is
    tiny but not 0, so Cardano's real root of the one-root case is huge (2e102 at Q = 7e-309),
    and the three-root case used to be blended with it arithmetically, which cancelled the root
    away (-1, -1, -2 came out: the thorough profile's section_label_counts case, t = 0, -1, -2
    at psi = 0 of (1, 1e-308, -3)). Against mpmath's roots in 50 digits."""
    coef = [lead, 3.0 * lead, 2.0 * lead, -lead * tiny]
    got = real_cubic_roots(*coef)
    mp.mp.dps = 50
    exact = sorted(
        float(mp.re(z)) for z in mp.polyroots([mp.mpf(c) for c in coef], maxsteps=200, extraprec=400)
    )
    np.testing.assert_allclose(got, exact, rtol=0, atol=4 * np.finfo(float).eps * 2)


# ------------------------------------------------------- jacobian, aspect
@given(geometries(), poses())
@example(Manipulator(1.0, 2.0, 3.0), (0.0, -3.0, 6.103515625e-05))  # det 0.47, columns of size ~100
def test_jacobian_determinant_by_finite_differences(m, pose):
    pose = np.array(pose)
    eps = 1e-6
    cols = []
    for k in range(3):
        e = np.zeros(3)
        e[k] = eps
        cols.append((m.leg_lengths_squared(*(pose + e)) - m.leg_lengths_squared(*(pose - e))) / (2 * eps))
    fd = np.linalg.det(np.stack(cols, axis=-1))
    # Error of each difference quotient: rounding of rho^2 over 2 eps, plus eps^2 / 6 times a bound of
    # the third derivatives of (4)-(6) (trigonometric in psi, of size 32 A (A + |r|), A = |(b, d, h)|).
    # To first order it moves the determinant by err times the sum over columns of the product of the
    # other columns' norms (Hadamard); the determinant itself can be far smaller (cancellation).
    rho_max = max(np.max(m.leg_lengths_squared(*(pose + s * e))) for s in (-1, 1) for e in np.eye(3) * eps)
    size = np.sqrt(m.b**2 + m.d**2 + m.h**2)
    err = 10 * (np.finfo(float).eps * (1 + rho_max) / eps + eps**2 / 6 * 32 * size * (size + abs(pose[1])))
    norms = np.linalg.norm(np.stack(cols, axis=-1), axis=0)
    tol = (
        err * (norms[0] * norms[1] + norms[1] * norms[2] + norms[0] * norms[2])
        + 3 * err**2 * norms.max()
        + err**3
    )
    assert abs(m.jacobian_determinant(*pose) - fd) <= tol


@given(geometries(), poses())
def test_aspect_is_invariant_under_identification(m, pose):
    psi, r, g = pose
    # The sign of r_Gamma(psi) - r is invariant up to the rounding of r_Gamma (11) and of psi + pi
    # (16 eps of the terms, with the slope of r_Gamma): closer to Sigma_1, or on Sigma_2, only
    # "an aspect or a refusal" is claimed.
    rg = float(m.critical_r(psi))
    slope = abs(float(m.critical_r(psi + 1e-6)) - float(m.critical_r(psi - 1e-6))) / 2e-6
    rounding = 16 * np.finfo(float).eps * (abs(r) + abs(rg) + slope * (abs(psi) + np.pi))
    if g == 0 or abs(r - rg) <= rounding:
        for args in ((psi, r, g), (psi + np.pi, -r, -g)):
            try:
                assert m.aspect(*args) in (-1, 1)
            except ValueError as exc:
                assert "singular" in str(exc)
        return
    a = m.aspect(psi, r, g)
    assert a in (-1, 1)
    assert m.aspect(psi + np.pi, -r, -g) == a
    assert m.aspect(psi, r, -g) == -a


def test_aspect_rejects_singular_poses(example):
    with pytest.raises(ValueError, match="singular"):
        example.aspect(0.2, 0.5, 0.0)
    with pytest.raises(ValueError, match="singular"):
        example.aspect(0.2, float(example.critical_r(0.2)), 0.7)


def test_aspect_vectorised(example):
    a = example.aspect(np.array([0.1, 0.1]), np.array([5.0, -5.0]), 1.0)
    assert a.tolist() == [-1, 1]


# ------------------------------------------------------------- bad input
@pytest.mark.parametrize(
    "args, match",
    [
        ((0.0, 0.0, 1.0), "b must be positive"),
        ((-1.0, 0.0, 1.0), "b must be positive"),
        ((1.0, 0.0, 0.0), "h must be nonzero"),
        ((np.nan, 0.0, 1.0), "b must be finite"),
        ((1.0, np.inf, 1.0), "d must be finite"),
        ((1.0, 0.0, [1.0, 2.0]), "h must be a scalar"),
    ],
)
def test_bad_geometry(args, match):
    with pytest.raises(ValueError, match=match):
        Manipulator(*args)


@pytest.mark.parametrize(
    "rho, match",
    [
        ([1.0, -0.1, 1.0], "nonnegative"),
        ([1.0, np.nan, 1.0], "finite"),
        ([np.inf, 1.0, 1.0], "finite"),
        ([1.0, 1.0], r"shape \(3,\)"),
        (np.ones((4, 2)), r"shape \(3,\)"),
        (1.0, r"shape \(3,\)"),
    ],
)
def test_bad_leg_lengths(example, rho, match):
    with pytest.raises(ValueError, match="rho_sq") as info:
        example.direct_kinematics(rho)
    assert info.match(match)


def test_the_delegations_are_the_module_functions(example):
    """The reader's methods of Manipulator return what the functions of the later sections return."""
    from symmetric3rpr import assembly_modes, cusps, singularities

    psi = np.linspace(-1.5, 1.5, 7)
    pose = (0.3, 0.2, 0.5)
    np.testing.assert_array_equal(example.critical_r(psi), singularities.critical_r(example, psi))
    np.testing.assert_array_equal(example.deltoid(31), singularities.deltoid(example, 31))
    np.testing.assert_array_equal(example.cusp_angles(), singularities.cusp_angles(example))
    np.testing.assert_array_equal(example.bifurcation_values(), cusps.bifurcation_values(example))
    assert example.cusp_count(1.0) == cusps.cusp_count(example, 1.0)
    assert example.assembly_mode_label(*pose) == assembly_modes.assembly_mode_label(example, *pose)
    np.testing.assert_array_equal(
        example.characteristic_r(psi), assembly_modes.characteristic_r(example, psi)
    )
    assert example.jacobian_determinant(*pose) == singularities.jacobian_determinant(example, *pose)
    assert example.aspect(*pose) == singularities.aspect(example, *pose)


def test_the_delegations_have_the_module_functions_signatures():
    """Each delegation's signature is its module function's, with ``self`` for ``m``."""
    import inspect

    from symmetric3rpr import Manipulator, assembly_modes, cusps, singularities

    for module, names in (
        (singularities, ["jacobian_determinant", "aspect", "critical_r", "deltoid", "cusp_angles"]),
        (cusps, ["bifurcation_values", "cusp_count"]),
        (assembly_modes, ["assembly_mode_label", "characteristic_r"]),
    ):
        for name in names:
            method = inspect.signature(getattr(Manipulator, name))
            function = inspect.signature(getattr(module, name))
            assert list(method.parameters)[1:] == list(function.parameters)[1:], name
            assert [p.default for p in method.parameters.values()][1:] == [
                p.default for p in function.parameters.values()
            ][1:], name


# ------------------------------------------------ the public readers of issue 19
@given(geometries(), st.floats(-10.0, 10.0), st.floats(-5.0, 5.0), st.floats(0.05, 5.0))
def test_axis_offsets_are_the_terms_of_the_leg_lengths(m, psi, r, g):
    a2, a3 = m.axis_offsets(psi)
    # by hand from the base and the mirrored platform: B2 - A2 and B3 - A3 in the pose's frame
    assert a2 == m.b * np.cos(psi) and a3 == m.d * np.cos(psi) + m.h * np.sin(psi)
    rho_sq = m.leg_lengths_squared(psi, r, g)
    size = 4.0 * (r * r + g * g + a2 * a2 + a3 * a3 + 1.0)
    expected = 4.0 * (np.array([a2, a3]) - r) ** 2 + 4.0 * g * g
    np.testing.assert_allclose(rho_sq[1:], expected, rtol=0, atol=1e-13 * size)
    with pytest.raises(TypeError, match="psi"):
        m.axis_offsets("0.3")


@given(geometries(), poses())
def test_psi_r_solutions_are_those_of_the_direct_kinematics(m, pose):
    psi, r, g = pose
    size = m.b + abs(m.d) + abs(m.h)
    # a simple root of (9): at distance w from Gamma its rounding is about eps * size^2 / (size w)
    w = abs(r - float(critical_r(m, psi)))
    assume(w > 1e-3 * size)
    delta = m.deltas(psi, r)
    psis, rs = m.psi_r_solutions(delta[0], delta[1])
    assert psis.shape == (3,) and rs.shape == (3,)
    # the given (psi, r) is one of them (modulo (psi + pi, -r)), and each solves (7)-(8)
    ok = np.isfinite(psis)
    found = m.deltas(psis[ok], rs[ok])
    scale = 1.0 + np.abs(rs[ok]) * size + size**2
    assert np.all(np.abs(found - delta) <= 1e-9 * scale[:, None])

    def turn(x):
        return abs(np.angle(np.exp(1j * x)))

    dist = [
        min(turn(p - psi) + abs(q - r), turn(p - psi - np.pi) + abs(q + r))
        for p, q in zip(psis[ok], rs[ok], strict=True)
    ]
    assert min(dist) <= 1e-12 * (size + abs(r)) * size / w
    with pytest.raises(ValueError, match="delta_err"):
        m.psi_r_solutions(delta[0], delta[1], delta_err=-1.0)
    with pytest.raises(ValueError, match="delta2"):
        m.psi_r_solutions(np.nan, delta[1])


@given(
    geometries(),
    st.floats(-np.pi / 2, np.pi / 2, exclude_max=True),
    st.floats(-2.0, 2.0),
    st.sampled_from([-1e-6, -1e-8, -1e-10, 1e-10, 1e-8]),
    st.sampled_from([-12, -6, 6, 12]),
)
@example(Manipulator(1.0, 0.0, 1.0), 0.3, 0.5, -1e-8, -12)
def test_counts_do_not_depend_on_the_unit(m, psi, r, g2_rel, k):
    """Direct kinematics is equivariant under a change of unit (issue 20: a fixed term in the
    S2 test made a tiny manipulator see real solutions that its unit-size twin has not).

    The joint point of (psi, r) with g^2 = g2_rel (r^2 + rho1^2 / 4) (complex g where negative,
    next to S2), and the same point for the manipulator scaled by 2**k (exact in floating point,
    so every relative rounding is the same): the counts agree, and the solutions scale exactly.
    """
    c, s = np.cos(psi), np.sin(psi)
    a = np.array([0.0, m.b * c, m.d * c + m.h * s])
    e2 = (a - r) ** 2
    g2 = g2_rel * (r * r + float(e2.max()))
    rho = 4.0 * (e2 + g2)
    assume(np.all(rho > 0))
    unit = 2.0**k
    twin = Manipulator(m.b * unit, m.d * unit, m.h * unit)
    sols, twin_sols = m.direct_kinematics(rho), twin.direct_kinematics(rho * unit * unit)
    assert np.array_equal(np.isnan(sols[:, 0]), np.isnan(twin_sols[:, 0])), (sols, twin_sols)
    real = ~np.isnan(sols[:, 0])
    # equal, but for numbers that a scaling takes into the subnormal range (below tiny, 2**-1022)
    tiny = np.finfo(float).tiny
    np.testing.assert_allclose(twin_sols[real, 0], sols[real, 0], rtol=0, atol=tiny)
    np.testing.assert_allclose(twin_sols[real, 1:] / unit, sols[real, 1:], rtol=0, atol=tiny / min(unit, 1.0))
