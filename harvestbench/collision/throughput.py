"""How fast the shared checker is: states per second, one at a time and batched."""

from __future__ import annotations

import time

import numpy as np

from .checker import CollisionChecker


def measure_throughput(checker: CollisionChecker, samples: int = 5000, seed: int = 0) -> dict[str, float]:
    """Check `samples` seeded uniform random configurations, one call each and then in one batch.

    Returns states_per_s_single, states_per_s_batch, us_per_state_single, collision_fraction
    (the share that are invalid: in collision, self-collision) and samples.
    """
    Q = checker.robot.random_configurations(samples, np.random.default_rng(seed))
    t0 = time.perf_counter()
    single = np.array([checker.is_valid(q) for q in Q])
    t_single = time.perf_counter() - t0
    t0 = time.perf_counter()
    batch = checker.is_valid_batch(Q)
    t_batch = time.perf_counter() - t0
    if not np.array_equal(single, batch):
        raise AssertionError("single and batched checks disagree on the same configurations")
    return {
        "samples": samples,
        "states_per_s_single": samples / t_single,
        "states_per_s_batch": samples / t_batch,
        "us_per_state_single": 1e6 * t_single / samples,
        "collision_fraction": float(1.0 - single.mean()),
    }
