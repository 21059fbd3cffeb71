"""An independent replay of a plan's segments for the tests (issue 20: verified on its segments).

Every straight joint segment between two samples is followed from the pose at its first sample in
``pieces`` equal sub-steps by Newton's method on the leg lengths (4)-(6), written out again here
(Cramer's rule, vectorised over the segments, in extended precision: far out in r on thin
triangles the jacobian's condition reaches 1e9, where a double-precision solve loses the pose).
At every sub-step the pose must exist (Newton converges to rounding), and g and r - r_Gamma(psi), the two factors of det J (Section III), must
keep their signs; at the end of the segment the pose must be the next sample's pose (to rounding,
or to the pose's conditioning where J is nearly singular: :func:`_end_tolerance`). Fixed equal
sub-steps, unlike the adaptive ones of symmetric3rpr.segments.
"""

import numpy as np

WIDE = np.longdouble  # 64-bit mantissa on x86 (on machines without it, plain double)
_WIDE_EPS = float(np.finfo(WIDE).eps)


def _legs_and_jacobian(m, x):
    """The legs' squares (4)-(6) and their jacobian, in extended precision."""
    x = np.asarray(x, dtype=WIDE)
    psi, r, g = x[:, 0], x[:, 1], x[:, 2]
    b, d, h = WIDE(m.b), WIDE(m.d), WIDE(m.h)
    c, s = np.cos(psi), np.sin(psi)
    a = np.stack([0 * psi, b * c, d * c + h * s], -1)
    da = np.stack([0 * psi, -b * s, -d * s + h * c], -1)
    e = a - r[:, None]
    legs = 4 * (e * e + (g * g)[:, None])
    jac = np.stack([8 * e * da, -8 * e, 8 * np.repeat(g[:, None], 3, axis=1)], -1)
    return legs, jac


def _det3(j):
    """Determinants of stacks of 3 x 3 matrices, written out (so that they keep the dtype)."""
    return (
        j[:, 0, 0] * (j[:, 1, 1] * j[:, 2, 2] - j[:, 1, 2] * j[:, 2, 1])
        - j[:, 0, 1] * (j[:, 1, 0] * j[:, 2, 2] - j[:, 1, 2] * j[:, 2, 0])
        + j[:, 0, 2] * (j[:, 1, 0] * j[:, 2, 1] - j[:, 1, 1] * j[:, 2, 0])
    )


def _solve3(jac, rhs):
    """Cramer's rule for stacks of 3 x 3 systems."""
    det = _det3(jac)
    out = np.empty_like(rhs)
    for k in range(3):
        jk = jac.copy()
        jk[:, :, k] = rhs
        out[:, k] = _det3(jk) / np.where(det == 0, np.nan, det)
    return out


def replay_segments(m, rho_sq, poses, pieces=16):
    """Whether each segment of the plan passes the replay (see the module docstring), bool (N - 1,),
    and min |det J| (512 |b h g (r_Gamma - r)|, Section III) over the replay's sub-steps and the first sample."""
    rho_sq, poses = np.asarray(rho_sq, dtype=float), np.asarray(poses, dtype=float)
    a, b = rho_sq[:-1].astype(WIDE), rho_sq[1:].astype(WIDE)
    x = poses[:-1].astype(WIDE)
    size = 1.0 + np.max(np.abs(rho_sq), axis=1)
    tol = 1e-10 * np.maximum(size[:-1], size[1:])
    rounding = 64 * np.finfo(float).eps * np.maximum(size[:-1], size[1:])  # of the plan's legs

    def factors(p):
        return np.sign(p[:, 2]), np.sign(m.critical_r(p[:, 0]) - p[:, 1])

    def det(p):
        return np.abs(512 * m.b * m.h * p[:, 2] * (m.critical_r(p[:, 0]) - p[:, 1]))

    g0, d0 = factors(x)
    ok = np.ones(len(a), dtype=bool)
    least = float(det(poses[:1])[0])
    for k in range(1, pieces + 1):
        target = a + (b - a) * (k / pieces)
        for _ in range(30):
            legs, jac = _legs_and_jacobian(m, x)
            if np.all(
                np.max(np.abs(legs - target), axis=1) <= 64 * _WIDE_EPS * np.maximum(size[:-1], size[1:])
            ):
                break
            step = _solve3(jac, target - legs)
            x = np.where(np.isfinite(step), x + step, x)
        legs, _ = _legs_and_jacobian(m, x)
        residual = np.max(np.abs(legs - target), axis=1).astype(float)
        ok &= residual <= tol
        g1, d1 = factors(x.astype(float))
        ok &= (g1 == g0) & (d1 == d0)
        least = min(least, float(np.min(det(x.astype(float)), initial=np.inf)))
    scale = max(m.b, abs(m.d), abs(m.h))
    known = np.maximum(residual, rounding)  # how well the end's legs are met, and the sample's
    ok &= np.max(np.abs(x.astype(float) - poses[1:]) * [scale, 1, 1], axis=1) <= _end_tolerance(
        m, poses, known, scale, rho_sq[1:]
    )
    return ok, least


def _end_tolerance(m, poses, tol, scale, ends_rho_sq):
    """How far the replay's end may be from the next sample: 1e-7 of the poses' size, or the pose
    error that legs known to ``tol`` (the end's residual, at least the plan's rounding of its
    legs) leave, tol times the row sums of |J^-1| (its conditioning), whichever is larger: two
    poses whose legs agree to rounding can differ by more when J is nearly singular, as far out
    in r for thin triangles (legs 3,000 times h). The second never beyond a tenth of the
    segment's move or a quarter of the distance from the end to the nearest other solution of
    its legs, whichever is larger, so that an end on another solution still fails.

    That distance is at least the end's clearance min(|g|, |r - r_Gamma|) or so, and is taken as
    a quarter of the clearance where that is enough; where it is not, it is computed: the second
    nearest of the direct kinematics' solutions at the end's legs (the nearest is the end's own).
    Next to a cusp of Sigma_1 the null direction of J is nearly tangent to Sigma_1, and the other
    solution across it can be 1e3 times the clearance away (the thorough profile's case in
    test_strokes: clearance 5e-7 in r, the other solution 8.5e-4 away)."""
    ends, weight = poses[1:], np.array([scale, 1.0, 1.0])
    _, jac = _legs_and_jacobian(m, ends)
    eye = np.eye(3, dtype=WIDE)
    inverse = np.stack([_solve3(jac, np.broadcast_to(eye[k], ends.shape)) for k in range(3)], -1)
    spread = np.nan_to_num(tol * np.max(np.abs(inverse.astype(float)) @ np.ones(3) * weight, axis=1), nan=0.0)
    move = np.max(np.abs(np.diff(poses, axis=0)) * weight, axis=1)
    clearance = np.minimum(np.abs(ends[:, 2]), np.abs(ends[:, 1] - m.critical_r(ends[:, 0])))
    cap = np.maximum(0.1 * move, 0.25 * clearance)
    tight = np.flatnonzero(spread > cap)
    if len(tight):
        sols = m.direct_kinematics(np.asarray(ends_rho_sq, dtype=float)[tight])
        apart = np.max(np.abs(sols - ends[tight][:, None, :]) * weight, axis=2)
        apart = np.sort(np.where(np.isnan(apart), np.inf, apart), axis=1)
        cap[tight] = np.maximum(cap[tight], 0.25 * apart[:, 1])
    return np.maximum(1e-7 * (scale + np.max(np.abs(poses))), np.minimum(spread, cap))
