"""symmetric3rpr.segments: a joint path verified on its segments (issue 20)."""

import itertools

import mpmath
import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from symmetric3rpr import Manipulator, segments
from symmetric3rpr.assembly_modes import length_scale
from symmetric3rpr.example_plan import paper_example_plan
from symmetric3rpr.segments import pose_resolution, verify_segments
from symmetric3rpr.singularities import singularity_distances

from .conftest import fewer_examples, geometries
from .segment_replay import replay_segments


def test_the_paper_plan_passes_and_its_least_det_is_along_the_path():
    plan = paper_example_plan()
    check = verify_segments(plan.manipulator, plan.rho_sq, plan.poses, scale=plan.scale)
    assert check.all_ok and len(check.ok) == len(plan) - 1
    det = np.abs(plan.manipulator.jacobian_determinant(*plan.poses.T))
    assert np.min(check.min_abs_det) <= det.min() * (1 + 1e-12)
    ok, least = replay_segments(plan.manipulator, plan.rho_sq, plan.poses)
    assert ok.all() and np.min(check.min_abs_det) >= least / 2.25


def test_a_jump_to_another_solution_fails():
    """The next sample's pose is another solution of the direct kinematics at its joint point."""
    m = Manipulator(1, 0, 1)
    poses = np.array([[0.3, 0.1, 0.8], [0.32, 0.1, 0.8]])
    rho = m.leg_lengths_squared(*poses.T)
    sols = m.direct_kinematics(rho[1])
    other = next(
        p
        for p in sols
        if np.isfinite(p[0]) and np.max(np.abs(p - poses[1])) > 0.1 and m.aspect(*p) == m.aspect(*poses[1])
    )
    assert verify_segments(m, rho, poses).all_ok
    assert not verify_segments(m, rho, np.array([poses[0], other])).all_ok


@fewer_examples(3)
@given(geometries(), st.floats(-1.5, 1.5), st.floats(0.05, 1.0), st.floats(0.01, 0.5))
def test_a_segment_across_sigma1_fails(m, psi, g, offset):
    """From one side of Gamma to the other at fixed psi and g: det J changes sign on the way."""
    rg = float(m.critical_r(psi))
    poses = np.array([[psi, rg - offset, g], [psi, rg + offset, g]])
    rho = m.leg_lengths_squared(*poses.T)
    check = verify_segments(m, rho, poses)
    assert not check.all_ok and np.isnan(check.min_abs_det[0])
    assert not replay_segments(m, rho, poses)[0][0]


@pytest.mark.parametrize("geometry, psi", [((1, 1.36079e-139, 1), 0.0), ((1, 0, 1), 2.225073858507e-311)])
def test_a_segment_across_sigma1_with_tiny_terms_fails_without_a_warning(geometry, psi):
    """The thorough profile's cases: d = 1.4e-139 at psi = 0 makes a_3 tiny, the jacobian's inverse
    about 1e139 and its ratio to a factor overflow; psi = 2.2e-311 (subnormal) makes the jacobian's
    determinant divide by zero. Each was a RuntimeWarning, an error in the tests."""
    m = Manipulator(*geometry)
    rg = float(m.critical_r(psi))
    poses = np.array([[psi, rg - 0.5, 1.0], [psi, rg + 0.5, 1.0]])
    check = verify_segments(m, m.leg_lengths_squared(*poses.T), poses)
    assert not check.all_ok and np.isnan(check.min_abs_det[0])
    assert pose_resolution(m, [0.3, 0.2, 0.0]) == np.inf  # on Sigma_2: nothing to resolve


def test_bad_shapes():
    m = Manipulator(1, 0, 1)
    with pytest.raises(ValueError, match="same shape"):
        verify_segments(m, np.zeros((3, 3)), np.zeros((2, 3)))
    with pytest.raises(ValueError, match="at least one sample"):  # said "same shape" of two (0, 3)
        verify_segments(m, np.zeros((0, 3)), np.zeros((0, 3)))


# ------------------------------------------------- how finely the legs fix a pose
def _exact_factor_moves(m, pose, digits=50):
    """max over s in {-1, 1}^3 of how far g and r_Gamma(psi) - r move, each over itself, when the
    legs' squares move by s times 4 eps of their size: the perturbed systems (4)-(6) solved by
    Newton's method in mpmath at 50 digits (the plain equations, LU solves), r_Gamma by (11)."""
    with mpmath.workdps(digits):
        start = mpmath.matrix([float(v) for v in pose])
        b, d, h = (mpmath.mpf(float(v)) for v in (m.b, m.d, m.h))

        def legs_and_jacobian(x):
            p, q, w = x[0], x[1], x[2]
            c, sn = mpmath.cos(p), mpmath.sin(p)
            a, da = (0, b * c, d * c + h * sn), (0, -b * sn, -d * sn + h * c)
            legs = mpmath.matrix([4 * ((ai - q) ** 2 + w**2) for ai in a])
            jac = mpmath.matrix(
                [[8 * (ai - q) * dai, -8 * (ai - q), 8 * w] for ai, dai in zip(a, da, strict=True)]
            )
            return legs, jac

        def factors(x):
            c, sn = mpmath.cos(x[0]), mpmath.sin(x[0])
            r_gamma = c / h * ((h * h + b * d - d * d) * c * sn + (2 * d - b) * h * c * c + (b - d) * h)
            return x[2], r_gamma - x[1]

        exact, _ = legs_and_jacobian(start)
        size = 4 * np.finfo(float).eps * float(max(abs(v) for v in exact))
        f0, worst = factors(start), 0.0
        for signs in itertools.product((-1, 1), repeat=3):
            target = exact + mpmath.matrix([sgn * mpmath.mpf(size) for sgn in signs])
            x = start.copy()
            for _ in range(30):
                legs, jac = legs_and_jacobian(x)
                x = x + mpmath.lu_solve(jac, target - legs)
            legs, _ = legs_and_jacobian(x)
            assert mpmath.norm(legs - target, mpmath.inf) < mpmath.mpf(10) ** (10 - digits) * (
                1 + mpmath.norm(exact, mpmath.inf)
            )
            worst = max(worst, *(float(abs((f1 - f) / f)) for f1, f in zip(factors(x), f0, strict=True)))
    return worst


@pytest.mark.parametrize(
    "geometry, pose",
    [
        ((1, 0, 1), [-0.26179938779914935, -0.17677659529663697, 0.4]),  # 1e-7 from Sigma_1
        ((1, 0, 1), [0.3, 1.0, 0.5]),
        ((0.3, 3.369696249900616, 0.05), [-0.60835456, 80.65774336, -1.33936402]),  # far out in r
        ((1, 0.3, 1e-4), [-1.570732834735196, -1575.000067592593, -0.3]),
        ((0.3046875, 3.34375, -2.9453125), [-1.0195312499354516, -0.7926283476817645, -1.0000000000792355]),
    ],
)
def test_pose_resolution_against_exact_perturbed_solves(geometry, pose):
    """The linear estimate (the rounding of the legs carried to the factors of det J through the
    inverse jacobian of the reduced rows) is what solving the rounded legs exactly moves them by:
    within 5 % away from the singular surfaces, within a factor 2 next to them, where the legs'
    second order is of the rounding's size (at 1e-7 from Sigma_1, or 1e-6 from it at legs
    1e3 times the triangle)."""
    m = Manipulator(*geometry)
    expected = _exact_factor_moves(m, pose)
    estimate = float(pose_resolution(m, pose))
    assert expected / 2 <= estimate <= 2 * expected
    if np.min(singularity_distances(m, pose)) > 1e-3 * length_scale(m):
        assert estimate == pytest.approx(expected, rel=0.05)


def test_pose_resolution_of_a_pose_its_legs_cannot_fix():
    """r = 78750 on the triangle (1, 0.3, 1e-6): 4 g^2 = 0.36 against legs of 2.5e10 rounded to
    1e-5, and r known from the legs' differences only to 3e-6, so r^2 to 0.4: g is not fixed."""
    m = Manipulator(1, 0.3, 1e-6)
    assert pose_resolution(m, [-0.523598140677664, 78750.37527837271, -0.3]) > 1
    assert pose_resolution(m, [-0.523598140677664, 78750.37527837271, 0.0]) == np.inf


@given(st.integers(0, 2**32 - 1))
def test_usable_gives_the_verdict_of_lapack_det(seed):
    """_usable asks np.linalg.det only where the cofactor determinant cannot decide alone: the same
    verdict (finite and invertible) on matrices of every scale, nearly singular ones (a row a
    combination of the others, perturbed by 1e-300 to 1 of its size), singular ones, zeros in the
    reduced jacobian's places, subnormal, huge and non-finite entries."""
    rng = np.random.default_rng(seed)
    n = 300
    with np.errstate(all="ignore"):  # overflow to inf and underflow are cases too
        jac = _matrices(rng, n)
    finite = np.all(np.isfinite(jac), axis=(1, 2))
    with np.errstate(all="ignore"):
        det = np.linalg.det(np.where(finite[:, None, None], jac, np.eye(3)))
    expected = finite & np.isfinite(det) & (np.abs(det) > 0)
    got = jac.copy()
    assert np.array_equal(segments._usable(got), expected)
    assert np.array_equal(got[expected], jac[expected]) and np.all(got[~expected] == np.eye(3))


def _matrices(rng, n):
    """The matrices of test_usable_gives_the_verdict_of_lapack_det."""
    jac = rng.normal(size=(n, 3, 3)) * 10.0 ** rng.uniform(-320, 300, (n, 1, 1))
    jac *= 10.0 ** rng.uniform(-40, 40, (n, 3, 3)) * (rng.uniform(size=(n, 1, 1)) < 0.3) + (
        rng.uniform(size=(n, 1, 1)) >= 0.3
    )
    near = rng.uniform(size=n) < 0.4
    mix = rng.normal(size=(n, 2, 1))
    jac[near, 2] = (mix[:, 0] * jac[:, 0] + mix[:, 1] * jac[:, 1])[near] * (
        1 + 10.0 ** rng.uniform(-300, 0, (n, 1)) * rng.normal(size=(n, 3))
    )[near]
    jac[rng.uniform(size=n) < 0.1, 2] = 0.0
    structured = rng.uniform(size=n) < 0.3
    jac[structured, 0, 0] = 0.0
    jac[structured, 1:, 2] = 0.0
    jac[rng.uniform(size=n) < 0.05, 1, 1] = rng.choice([np.inf, -np.inf, np.nan])
    return jac
