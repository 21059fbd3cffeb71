"""The joint points the benchmarks share: leg lengths of random poses of the paper's example."""

import numpy as np

from symmetric3rpr import Manipulator


def example_joint_points(n):
    """The manipulator b = 1, d = 0, h = 1 and the leg lengths (n, 3) of n random poses (seeded)."""
    m = Manipulator(1.0, 0.0, 1.0)
    rng = np.random.default_rng(2024)
    poses = np.stack(
        [rng.uniform(-np.pi / 2, np.pi / 2, n), rng.normal(0, 1, n), rng.normal(0, 1, n)], axis=-1
    )
    return m, m.leg_lengths_squared(poses[:, 0], poses[:, 1], poses[:, 2])
