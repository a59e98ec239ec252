"""How fast the shared checker is, per backend, and whether the backends agree."""

from __future__ import annotations

import time

import numpy as np

from ._checker import CollisionChecker


def measure_throughput(checker: CollisionChecker, samples: int = 5000, seed: int = 0,
                       repeats: int = 1) -> dict[str, float]:
    """Check `samples` seeded uniform random configurations, one call each and then in one batch.

    Returns states_per_s_single, states_per_s_batch (medians over `repeats`), us_per_state_single,
    collision_fraction (the share that are invalid) and samples.
    """
    Q = checker.robot.random_configurations(samples, np.random.default_rng(seed))
    checker.is_valid_batch(Q[:2])  # compile / warm up
    singles, batches, single = [], [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        single = np.array([checker.is_valid(q) for q in Q])
        singles.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        batch = checker.is_valid_batch(Q)
        batches.append(time.perf_counter() - t0)
        if not np.array_equal(single, batch):
            raise AssertionError("single and batched checks disagree on the same configurations")
    t_single, t_batch = float(np.median(singles)), float(np.median(batches))
    return {
        "samples": samples,
        "states_per_s_single": samples / t_single,
        "states_per_s_batch": samples / t_batch,
        "us_per_state_single": 1e6 * t_single / samples,
        "collision_fraction": float(1.0 - single.mean()),
    }


def sample_configurations(robot, samples: int, seed: int, around: np.ndarray | None = None,
                          spread: float = 0.05) -> np.ndarray:
    """`samples` seeded configurations (samples, dof): uniform inside the limits, or (with `around`,
    a (dof,) posture) normal around it with `spread` [rad | m] per joint, clipped to the limits."""
    rng = np.random.default_rng(seed)
    if around is None:
        return robot.random_configurations(samples, rng)
    return np.clip(around + rng.normal(0.0, spread, size=(samples, robot.dof)), robot.lower, robot.upper)


def compare_backends(checker: CollisionChecker, samples: int = 10000, seed: int = 0,
                     around: np.ndarray | None = None, spread: float = 0.05) -> dict[str, float]:
    """Validity of `samples` seeded configurations (see `sample_configurations`) on python-fcl and on
    the fast backend.

    misses : configurations python-fcl finds in collision that the fast backend calls free (must be 0);
    false_positives : configurations python-fcl finds free that the fast backend calls a contact;
    reference_valid : configurations python-fcl finds free. `checker` itself checks on its backend.
    """
    Q = sample_configurations(checker.robot, samples, seed, around, spread)
    of = {b: checker if checker.backend == b else checker.variant(backend=b) for b in ("fcl", "fast")}
    reference = of["fcl"].is_valid_batch(Q)
    fast = of["fast"].is_valid_batch(Q)
    return {"samples": samples, "agree": int(np.sum(reference == fast)), "reference_valid": int(reference.sum()),
            "misses": int(np.sum(fast & ~reference)), "false_positives": int(np.sum(~fast & reference)),
            "false_positive_rate": float(np.sum(~fast & reference) / max(1, np.sum(reference))),
            "invalid_fraction": float(1.0 - reference.mean())}
