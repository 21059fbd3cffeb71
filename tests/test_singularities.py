"""Section III: Gamma (11), the curve C (12) and its cusps (13)-(14), normals and circle; singular poses.

Each function is checked against something other than its own formula: finite differences of
Phi, the discriminant of the cubic (9), numerically located stationary points and triple roots,
finite differences of the parameterisation (12), the numbers printed in the paper.
"""

import numpy as np
import pytest
import sympy as sp
from hypothesis import assume, given
from hypothesis import strategies as st

from symmetric3rpr import Manipulator, paper_example
from symmetric3rpr import singularities as sg
from symmetric3rpr.assembly_modes import inside_deltoid
from symmetric3rpr.singularities import (
    cubic_discriminant,
    cusp_points,
    deltoid_rational,
    is_hypocycloid,
    jacobian_phi,
    singularity_distances,
)
from symmetric3rpr.symbolic.derivations import b, d, h, stationary_cubic

from .conftest import GEOMETRIES, geometries, poses


def phi_jacobian_fd(m, psi, r, eps=1e-6):
    """det dPhi/d(psi, r) by central finite differences of m.deltas."""
    dpsi = (m.deltas(psi + eps, r) - m.deltas(psi - eps, r)) / (2 * eps)
    dr = (m.deltas(psi, r + eps) - m.deltas(psi, r - eps)) / (2 * eps)
    return dpsi[..., 0] * dr[..., 1] - dpsi[..., 1] * dr[..., 0]


def discriminant(coef):
    return cubic_discriminant(*np.moveaxis(coef, -1, 0))


def test_cubic_discriminant_is_the_product_of_squared_root_differences():
    rng = np.random.default_rng(11)
    for coef in rng.normal(size=(50, 4)):
        r = np.roots(coef)
        expected = coef[0] ** 4 * np.prod([(r[i] - r[j]) ** 2 for i, j in ((0, 1), (0, 2), (1, 2))]).real
        assert cubic_discriminant(*coef) == pytest.approx(expected, rel=1e-8, abs=1e-10)


def real_root_count(m, delta):
    coef = m.cubic_coefficients(delta[..., 0], delta[..., 1])
    return np.array([np.sum(np.abs(np.roots(c).imag) < 1e-7) for c in coef.reshape(-1, 4)])


def stationary_parameters(m, n=20001):
    """Cusps of C found numerically: the parameters where |d/dpsi Phi(psi, r_Gamma(psi))| is a local minimum ~ 0."""
    psi = np.linspace(-np.pi / 2, np.pi / 2, n, endpoint=False)
    pts = m.deltas(psi, m.critical_r(psi))
    speed = np.linalg.norm(np.roll(pts, -1, axis=0) - np.roll(pts, 1, axis=0), axis=-1)
    idx = np.flatnonzero((speed < np.roll(speed, 1)) & (speed <= np.roll(speed, -1)))
    typical = np.median(speed)
    return psi[idx[speed[idx] < 0.05 * typical]]


# ------------------------------------------------------------------- Gamma
@pytest.mark.parametrize("m", GEOMETRIES, ids=repr)
def test_critical_r_is_where_phi_is_singular(m):
    psi = np.linspace(-np.pi / 2, np.pi / 2, 41)
    r = m.critical_r(psi)
    scale = np.max(np.abs(phi_jacobian_fd(m, psi, r + 1.0)))
    assert np.max(np.abs(phi_jacobian_fd(m, psi, r))) < 1e-6 * scale
    # det changes sign across Gamma
    assert np.all(phi_jacobian_fd(m, psi, r + 0.1) * phi_jacobian_fd(m, psi, r - 0.1) < 0)
    np.testing.assert_allclose(jacobian_phi(m, psi, r + 0.3), phi_jacobian_fd(m, psi, r + 0.3), rtol=1e-6)


@given(geometries(), st.floats(-10, 10))
def test_critical_r_odd_under_half_turn(m, psi):
    """Section III-A: r(psi + pi) = -r(psi)."""
    assert m.critical_r(psi + np.pi) == pytest.approx(-m.critical_r(psi), abs=1e-9)


@given(geometries(), st.lists(st.floats(-1e3, 1e3), min_size=1, max_size=40))
def test_critical_r_unchecked_gives_the_same_floats(m, psi):
    """The inner loops' unchecked form: bit for bit the floats of critical_r, on any slice of angles."""
    psi = np.array(psi)
    full = sg.critical_r(m, psi)
    assert full.tobytes() == sg.critical_r_unchecked(m, psi).tobytes()
    assert full[1::2].tobytes() == sg.critical_r_unchecked(m, psi[1::2]).tobytes()


# ---------------------------------------------------------------- curve C
@pytest.mark.parametrize("m", GEOMETRIES, ids=repr)
def test_deltoid_is_the_discriminant_locus(m):
    """Points of C annul the discriminant of (9); just inside C there are 3 real roots, just outside 1."""
    C = m.deltoid(301)
    assert C.shape == (301, 2)
    np.testing.assert_allclose(C[0], C[-1], atol=1e-12)
    coef = m.cubic_coefficients(C[:, 0], C[:, 1])
    scale = np.max(np.abs(coef), axis=-1) ** 4
    assert np.max(np.abs(discriminant(coef)) / scale) < 1e-9
    # offset along the normal, away from the cusps
    tangent = np.gradient(C, axis=0)
    normal = np.stack([-tangent[:, 1], tangent[:, 0]], -1)
    normal /= np.linalg.norm(normal, axis=-1, keepdims=True)
    cusps = cusp_points(m)
    far = np.min(np.linalg.norm(C[:, None, :] - cusps[None], axis=-1), axis=1) > 0.1 * np.ptp(C, axis=0).max()
    eps = 1e-5 * np.ptp(C, axis=0).max()
    counts = np.stack(
        [real_root_count(m, C[far] + eps * normal[far]), real_root_count(m, C[far] - eps * normal[far])], -1
    )
    assert np.all(np.sort(counts, axis=-1) == [1, 3]), np.sort(counts, axis=-1)[
        ~np.all(np.sort(counts, axis=-1) == [1, 3], axis=1)
    ]


@pytest.mark.parametrize("m", GEOMETRIES, ids=repr)
def test_deltoid_matches_rational_parameterisation(m):
    psi = np.linspace(-1.4, 1.4, 57)
    np.testing.assert_allclose(m.deltas(psi, m.critical_r(psi)), deltoid_rational(m, np.tan(psi)), atol=1e-10)


def test_deltoid_samples_hit_cusps():
    m = GEOMETRIES[1]
    C = m.deltoid(301)
    for cusp in cusp_points(m):
        assert np.min(np.linalg.norm(C - cusp, axis=-1)) < 1e-12


def test_hypocycloid_of_the_example(example):
    """Section III-C: C is a hypocycloid with three cusps inscribed in the circle of centre (1/4, 1/4), radius sqrt(9/8)."""
    C = example.deltoid(3001)
    dist = np.linalg.norm(C - 0.25, axis=-1)
    R = np.sqrt(9 / 8)
    assert dist.max() == pytest.approx(R, rel=1e-9)
    assert dist.min() == pytest.approx(R / 3, rel=1e-5)  # a deltoid's arcs come to R/3 of the centre
    np.testing.assert_allclose(np.linalg.norm(cusp_points(example) - 0.25, axis=-1), R, rtol=1e-12)


# ------------------------------------------------------------------ cusps
@pytest.mark.parametrize("m", GEOMETRIES, ids=repr)
def test_cusp_angles_are_stationary_points(m):
    """Equation (14) against stationary points of the parameterisation located numerically."""
    angles = m.cusp_angles()
    assert angles.shape == (3,) and np.all(np.diff(angles) > 0)
    assert np.all((angles >= -np.pi / 2) & (angles < np.pi / 2))
    found = stationary_parameters(m)
    assert len(found) == 3
    d = np.abs(np.mod(found[:, None] - angles[None, :] + np.pi / 2, np.pi) - np.pi / 2)
    assert np.all(d.min(axis=1) < 1e-3)


@pytest.mark.parametrize("m", GEOMETRIES, ids=repr)
def test_cusps_are_triple_roots_of_the_cubic(m):
    """At a cusp of C the cubic (9) has a triple root t = tan(psi_cusp) (homogeneous form)."""
    for psi, delta in zip(m.cusp_angles(), cusp_points(m), strict=True):
        a3, a2, a1, a0 = m.cubic_coefficients(*delta)
        c, s = np.cos(psi), np.sin(psi)

        # P(c, s) = a0 c^3 + a1 c^2 s + a2 c s^2 + a3 s^3 has (s cos - c sin)^3 as a factor:
        # check P and its first two derivatives along the circle vanish at psi.
        def P(x, a3=a3, a2=a2, a1=a1, a0=a0):
            cx, sx = np.cos(x), np.sin(x)
            return a0 * cx**3 + a1 * cx**2 * sx + a2 * cx * sx**2 + a3 * sx**3

        h = 1e-3
        vals = [P(psi), (P(psi + h) - P(psi - h)) / (2 * h), (P(psi + h) - 2 * P(psi) + P(psi - h)) / h**2]
        third = (P(psi + 2 * h) - 2 * P(psi + h) + 2 * P(psi - h) - P(psi - 2 * h)) / (2 * h**3)
        assert abs(vals[0]) < 1e-12 * (1 + abs(third))
        assert abs(vals[1]) < 1e-6 * (1 + abs(third))
        assert abs(vals[2]) < 1e-4 * (1 + abs(third))
        assert abs(third) > 1e-3
        del c, s


def test_cusp_angles_of_the_example(example):
    np.testing.assert_allclose(example.cusp_angles(), [-5 * np.pi / 12, -np.pi / 12, np.pi / 4], atol=1e-14)


def _harmonics(m, n=1201):
    """Fourier coefficients of delta2 + i delta3 along C, indexed by the power of exp(2 i psi)."""
    z = m.deltoid(n)[:-1] @ np.array([1.0, 1j])
    return np.fft.fft(z) / len(z)


@pytest.mark.parametrize(
    "bdh, expected",
    [
        ((1, 0, 1), True),
        ((2, 0, 2), True),
        ((0.7, 0, -0.7), True),
        ((1, 0.05, 1), False),
        ((1, 0, 1.05), False),
        ((1, 1, 1), False),
        ((1, 0.5, np.sqrt(3) / 2), False),
        ((1, 0.3, 0.7), False),
    ],
)
def test_is_hypocycloid_against_harmonics(bdh, expected):
    """A three-cusped hypocycloid has only two harmonics, e^{-i t} and e^{2i t} (or their mirror)."""
    m = Manipulator(*bdh)
    F = _harmonics(m)
    big = np.abs(F[-1]) + np.abs(F[1])
    pair_a = np.abs(F[1]) + np.abs(F[-2])  # the harmonics carrying b - h + i d
    pair_b = np.abs(F[-1]) + np.abs(F[2])  # those carrying b + h + i d
    only_two = min(pair_a, pair_b) < 1e-9 * big
    assert only_two == expected == is_hypocycloid(m)


def test_singularity_distances():
    m = paper_example()
    psi = 0.3
    d = singularity_distances(m, [[psi, m.critical_r(psi) + 0.2, -0.5]])
    np.testing.assert_allclose(d, [[0.5, 0.2]])
    assert m.jacobian_determinant(psi, m.critical_r(psi), 1.0) == pytest.approx(0.0, abs=1e-12)


@pytest.mark.parametrize(
    "call, match",
    [
        (lambda m: m.critical_r(np.nan), "psi must be finite"),
        (lambda m: m.deltoid(2), "n must be an integer >= 4"),
        (lambda m: sg.singular_on(m, [0.1, 0.2]), "pose must"),
        (lambda m: sg.singular_on(m, [0.1, 0.2, 0.3], tol=-1.0), "tol must be nonnegative"),
        (lambda m: sg.deltoid_normals(m, np.inf), "psi must be finite"),
    ],
)
def test_bad_input(example, call, match):
    with pytest.raises(ValueError, match=match):
        call(example)


# ------------------------------------------------ normals, circle, arrays of geometries
@pytest.mark.parametrize("m", GEOMETRIES, ids=repr)
def test_deltoid_normals_against_the_rational_parameterisation(m):
    """Normal to the tangent of (12) by finite differences, and pointing out of C (discriminant of (9))."""
    cusps = m.cusp_angles()
    frac = np.linspace(0.05, 0.95, 7)
    psi = np.concatenate(
        [c + frac * (n - c) for c, n in zip(cusps, np.append(cusps[1:], cusps[0] + np.pi), strict=True)]
    )
    psi = np.concatenate([psi, psi + np.pi, psi - 2 * np.pi])  # any turn
    normals = sg.deltoid_normals(m, psi)
    np.testing.assert_allclose(np.linalg.norm(normals, axis=-1), 1.0, rtol=1e-12)
    t, eps = np.tan(psi), 1e-6
    tangent = (deltoid_rational(m, t + eps) - deltoid_rational(m, t - eps)) / (2 * eps)
    tangent /= np.linalg.norm(tangent, axis=-1, keepdims=True)
    assert np.max(np.abs(np.sum(normals * tangent, axis=-1))) < 1e-6
    points = m.deltas(psi, m.critical_r(psi))
    size = np.ptp(cusp_points(m), axis=0).max()
    step = 1e-6 * size * normals  # the horns of C near a cusp are thin: width ~ (parameter distance)^3
    assert np.all(inside_deltoid(m, points - step)) and not np.any(inside_deltoid(m, points + step))


def test_deltoid_normals_at_a_cusp_are_those_of_the_arc_starting_there(example):
    cusps = example.cusp_angles()
    after = sg.deltoid_normals(example, cusps + 1e-6)
    np.testing.assert_allclose(sg.deltoid_normals(example, cusps), after, atol=1e-5)


def test_deltoid_circle_of_the_paper(example):
    """Section III-C: the hypocycloid is inscribed in the circle of centre (1/4, 1/4) and radius sqrt(9/8)."""
    centre, radius = sg.deltoid_circle(example)
    np.testing.assert_allclose(centre, [0.25, 0.25], atol=1e-14)
    assert radius == pytest.approx(np.sqrt(9 / 8), rel=1e-14)
    # inscribed: every point of C is inside the circle, the three cusps on it
    dist = np.linalg.norm(example.deltoid(601) - centre, axis=-1)
    assert dist.max() == pytest.approx(radius, rel=1e-12)


@given(geometries())
def test_deltoid_circle_passes_through_the_cusps(m):
    centre, radius = sg.deltoid_circle(m)
    np.testing.assert_allclose(np.linalg.norm(cusp_points(m) - centre, axis=-1), radius, rtol=1e-8)


def test_critical_r_and_cusp_angles_of_arrays_of_geometries():
    b, d, h = np.array([1.0, 2.0, 0.7]), np.array([0.0, -0.4, 1.5]), np.array([1.0, 0.3, -1.2])
    angles = sg.cusp_angles_of(b, d, h)
    psi = np.linspace(-1.5, 1.5, 5)
    for k in range(3):
        m = Manipulator(b[k], d[k], h[k])
        np.testing.assert_array_equal(angles[k], m.cusp_angles())
        np.testing.assert_array_equal(sg.critical_r_of(b[k], d[k], h[k], psi), m.critical_r(psi))


@given(geometries(), poses())
def test_singular_on_and_aspect(m, pose):
    psi, r, g = pose
    gap_g, gap_r = singularity_distances(m, pose)
    tol = sg.SINGULAR_TOL * max(m.b, abs(m.d), abs(m.h))  # relative to the manipulator's size
    assert sg.singular_tolerance(m) == tol
    expected = "Sigma2" if gap_g < tol else "Sigma1" if gap_r < tol else None
    assert sg.singular_on(m, pose) == expected
    assert sg.singular_on(m, (psi, r, 0.0)) == "Sigma2"
    assert sg.singular_on(m, (psi, float(m.critical_r(psi)), g + 1.0)) in ("Sigma1", "Sigma2")
    if expected is None:
        # the sign of det J (512 b h g (r_Gamma - r)) from the factors themselves
        assert sg.aspect(m, *pose) == np.sign(m.b * m.h * g * (m.critical_r(psi) - r))


@given(geometries(), poses(), st.sampled_from([0.03, 0.3, 3.0, 30.0]), st.sampled_from([1e-4, 1e4]))
def test_singular_on_does_not_change_with_the_unit(m, pose, factor, k):
    """singular_on of (kb, kd, kh) at (psi, kr, kg) is that of (b, d, h) at (psi, r, g), for k = 1e-4
    and 1e4, at poses ``factor`` times SINGULAR_TOL max(b, |d|, |h|) from Sigma_2 and from Sigma_1.
    The distances are computed to rounding (eps |r|, 1e-6 of the tolerance at most), and the
    factors stay a factor 3 or more from 1: the verdict is the same at every scale."""
    psi, r, g = pose
    size = max(m.b, abs(m.d), abs(m.h))
    gap = factor * sg.SINGULAR_TOL * size
    r_gamma = float(m.critical_r(psi))
    assume(min(abs(g), abs(r - r_gamma)) > 1000 * sg.SINGULAR_TOL * size)  # the pose off both, clearly
    mk, unit = Manipulator(k * m.b, k * m.d, k * m.h), np.array([1.0, k, k])
    for p in ((psi, r, g), (psi, r, gap), (psi, r_gamma + gap, g)):
        assert sg.singular_on(mk, np.array(p) * unit) == sg.singular_on(m, p), p


def test_direct_kinematics_at_a_cusp_is_singular(example):
    """A double root of (9), computed to about sqrt(eps), is still found singular with SINGULAR_TOL."""
    psi = 0.3
    rho_sq = example.leg_lengths_squared(psi, example.critical_r(psi), 0.5)
    sols = example.direct_kinematics(rho_sq)
    sols = sols[np.isfinite(sols[:, 0])]
    assert any(sg.singular_on(example, p) == "Sigma1" for p in sols)


def test_cubic_discriminant_unchecked_is_cubic_discriminant():
    rng = np.random.default_rng(19)
    a = rng.normal(size=(4, 40))
    np.testing.assert_array_equal(sg.cubic_discriminant_unchecked(*a), sg.cubic_discriminant(*a))
    d, size = sg.cubic_discriminant_unchecked(*a, with_scale=True)
    d2, size2 = sg.cubic_discriminant(*a, with_scale=True)
    np.testing.assert_array_equal(d, d2)
    np.testing.assert_array_equal(size, size2)
    # (t - 1)^2 (t + 2): a double root, discriminant 0; (t - 1)(t - 2)(t - 3): 1 * 4 * 1 = 4
    assert sg.cubic_discriminant_unchecked(1.0, 0.0, -3.0, 2.0) == 0.0
    assert sg.cubic_discriminant_unchecked(1.0, -6.0, 11.0, -6.0) == 4.0


def test_cusp_cubic_coefficients_against_sympy():
    """(13) as derived by sympy (the gcd of the numerators of the velocity of (12)), at random geometries."""
    derived = stationary_cubic()
    rng = np.random.default_rng(13)
    for bdh in rng.uniform([0.3, -2.0, -2.0], [3.0, 3.0, 2.0], (5, 3)):
        exact = [
            float(c.subs(dict(zip((b, d, h), map(sp.Float, bdh), strict=True)))) for c in derived.all_coeffs()
        ]
        np.testing.assert_allclose(
            sg.cusp_cubic_coefficients(Manipulator(*bdh)), exact, rtol=1e-12, atol=1e-12
        )


@given(geometries(), st.lists(st.floats(-np.pi / 2, np.pi / 2), min_size=1, max_size=50))
def test_curve_c_residuals_are_rounding(m, psi):
    """Every description of C agrees to rounding: a few dozen operations, so 1e3 eps, except the
    velocity by central differences, whose rounding is eps / step ~ 2e-10 (bound 1e-8)."""
    res = sg.curve_c_residuals(m, psi)
    eps = np.finfo(float).eps
    assert set(res) == {"disc_on_C", "rational", "velocity", "tan3psi", "disc13"}
    assert res["velocity"] < 1e-8
    assert max(v for k, v in res.items() if k != "velocity") < 1e3 * eps


def test_curve_c_residuals_see_a_wrong_formula(monkeypatch, example):
    """The residuals compare: a wrong (12) or a wrong (13) shows in them."""
    psi = np.linspace(-1.4, 1.4, 101)
    right = sg.deltoid_rational
    monkeypatch.setattr(sg, "deltoid_rational", lambda m, t: right(m, t) * 1.001)
    assert sg.curve_c_residuals(example, psi)["rational"] > 1e-4
    monkeypatch.setattr(sg, "deltoid_rational", right)
    right13 = sg.cusp_cubic_coefficients
    monkeypatch.setattr(sg, "cusp_cubic_coefficients", lambda m: right13(m) + np.array([0, 0, 0.01, 0]))
    res = sg.curve_c_residuals(example, psi)
    assert min(res["velocity"], res["tan3psi"], res["disc13"]) > 1e-4


def test_curvature_sign_changes(monkeypatch):
    """No inflection on the arcs of C (claim deltoid_shape proves it); a curve with inflections shows them."""
    assert [sg.curvature_sign_changes(m) for m in GEOMETRIES] == [0] * len(GEOMETRIES)
    assert sg.curvature_sign_changes(paper_example(), n=100) == 0  # cusps between samples
    x = np.linspace(0, 3, 301)  # a wave: its curvature changes sign at each multiple of pi/4 in 4x
    monkeypatch.setattr(sg, "deltoid", lambda m, n: np.column_stack([x, np.sin(4 * x)]))
    assert sg.curvature_sign_changes(paper_example(), n=301) == sum(
        1
        for k in range(1, 20)
        if any(lo < k * np.pi / 4 < hi for lo, hi in ((0.05, 0.95), (1.05, 1.95), (2.05, 2.95)))
    )
