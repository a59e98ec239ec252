"""`rrt_connect_native`: RRT-Connect compiled end to end on the fast backend's kernel.

The loop (sampling, nearest neighbour, extend, connect, motion checks) runs in one numba call per
batch of iterations; Python only starts batches until the time limit and extracts the path. The
algorithm is RRT-Connect (Kuffner and LaValle 2000) as OMPL's `rrt_connect` runs it, with VAMP's two
additions on by default: two trees, from the start and from the goal; the extending tree grows by at
most `range` toward a sample (uniform, or a randomised Halton sequence), the other tree then connects
toward the new node in steps of `range` until it reaches it (solved) or is blocked. The trees take
turns unless one holds at least twice the other's nodes (then the smaller extends: `balance`), and
a node whose extension failed only accepts samples within its dynamic-domain radius (Yershova et al.
2005: `dynamic_domain_radius`); `balance=False, dynamic_domain_radius=None` is OMPL's algorithm.
Euclidean joint-space distance, nearest neighbour by a linear scan over the nodes' coordinates joint
by joint. Before any tree grows, the straight motion start -> goal is checked (VAMP does the same; a
free problem is solved at once). Motions are checked by the block kernel (`collision._rake` in C
for sphere models, else `collision._block.motion_valid_block`: at the checker's joint steps, `LANES`
states at a time spread over the motion, the end in the first block) and counted on the checker
(whole blocks).

Random numbers come from the planner's own splitmix64 generator seeded by `seed`: no process-global
state, so a seed gives the same path in any process.
"""

from __future__ import annotations

import math
import threading
import time
from dataclasses import dataclass

import numpy as np
from numba import njit

from ..collision import _block as B
from ..collision import _kernels as K
from ..collision import _rake as R
from .._numba_cache import drop_stale_cache_once
from ._base import BasePlanner, SolveOutcome
from ._compiled import c_world, next_batch, require_compiled_world
from ._options import Options, option
from ._result import PlanStatus


def fresh_cache() -> None:
    """Before this module's first compile in a process: its cached kernels go where a collision kernel
    they are compiled with is newer (numba checks only this file)."""
    drop_stale_cache_once(__file__, K.__file__, B.__file__, R.__file__, what="the compiled planners' kernels")


#: tree capacity of a first batch (doubled whenever a tree fills)
INITIAL_NODES = 256
#: iterations of a first batch (later batches are sized from the measured time per iteration)
FIRST_BATCH = 32

SOLVED, RAN_OUT, TREE_FULL = 1, 0, 2


@dataclass(frozen=True)
class NativeRRTConnectOptions(Options):
    """Compiled RRT-Connect. The defaults are VAMP's, settled on MotionBenchMaker's 700 Panda problems
    (README, Results). range : longest motion added to a tree, joint-space units (default 1.0; None:
    OMPL's 20 % of the joint space's extent, which doubled the 95th percentile of planning time there);
    max_iterations : stop with timeout after this many samples (None: the time limit only); sampler :
    'uniform' or 'halton' (a randomised Halton sequence; no faster on that set); dynamic_domain_radius :
    a node whose extension fails accepts only samples within this distance from then on, shrinking by
    `dynamic_domain_alpha` at each further failure down to `dynamic_domain_min_radius` and growing by it
    at each success (Yershova et al. 2005; default 4.0, None: off); balance : the smaller tree extends
    while the larger holds at least 1 + `tree_ratio` (1.0) times its nodes, instead of strict turns
    (median 0.52 -> 0.35 ms and 95th percentile 11.4 -> 3.7 ms on that set, with the dynamic domain;
    False: OMPL's turns)."""

    range: float | None = option(1.0, "float", low=0.0, low_open=True, optional=True)
    max_iterations: int | None = option(None, "int", low=1, high=10**9)
    sampler: str = option("uniform", "text", choices=("uniform", "halton"))
    dynamic_domain_radius: float | None = option(4.0, "float", low=0.0, low_open=True, optional=True)
    dynamic_domain_alpha: float = option(1e-4, "float", low=0.0, high=0.999)
    dynamic_domain_min_radius: float = option(1.0, "float", low=0.0, low_open=True)
    balance: bool = option(True, "bool")
    tree_ratio: float = option(1.0, "float", low=0.0, low_open=True)


# --------------------------------------------------------------------------- compiled parts
@njit(cache=True)
def _next_u64(rng):
    """splitmix64: the next 64 random bits from the state rng (1,) uint64."""
    z = rng[0] + np.uint64(0x9E3779B97F4A7C15)
    rng[0] = z
    z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    return z ^ (z >> np.uint64(31))


@njit(cache=True)
def uniform01(rng):
    """A double uniform in [0, 1) from the generator state rng (1,) uint64 (53 random bits)."""
    return float(_next_u64(rng) >> np.uint64(11)) * (1.0 / 9007199254740992.0)


def halton_bases(dof: int) -> np.ndarray:
    """The first `dof` primes (dof,) float64: the Halton sequence's base of each joint."""
    primes: list[int] = []
    candidate = 2
    while len(primes) < dof:
        if all(candidate % p for p in primes if p * p <= candidate):
            primes.append(candidate)
        candidate += 1
    return np.array(primes, dtype=float)


@njit(cache=True)
def halton01(index, base, shift):
    """The radical inverse of index >= 1 in `base`, shifted by `shift` in [0, 1) modulo 1 (a randomised
    Halton coordinate, Cranley-Patterson rotation)."""
    f, r, i, b = 1.0, 0.0, index, int(base)
    while i > 0:
        f /= base
        r += f * (i % b)
        i //= b
    r += shift
    return r - 1.0 if r >= 1.0 else r


@njit(cache=True)
def _nearest(cols, size, q, dist):
    """Index of the node among the first `size` of cols (dof, cap) (the nodes' coordinates joint by
    joint) closest to q (dof,) (the first of equals); dist (cap,) is scratch. Joint by joint over all
    nodes, so that the loop over the nodes is a vector loop; each node's sum is the plain one (joints
    in order)."""
    c = cols[0]
    for k in range(size):
        e = c[k] - q[0]
        dist[k] = e * e
    for i in range(1, q.shape[0]):
        c, qi = cols[i], q[i]
        for k in range(size):
            e = c[k] - qi
            dist[k] += e * e
    best, best_d = 0, np.inf
    for k in range(size):
        if dist[k] < best_d:
            best, best_d = k, dist[k]
    return best


@njit(cache=True, inline="always")
def _add_node(nodes, cols, parents, radii, sizes, tree, q, parent):
    """Append q (dof,) to `tree` (nodes (2, cap, dof) and their copy by joint, cols (2, dof, cap)), its
    dynamic-domain radius unbounded."""
    k = sizes[tree]
    for i in range(q.shape[0]):
        nodes[tree, k, i] = q[i]
        cols[tree, i, k] = q[i]
    parents[tree, k] = parent
    radii[tree, k] = np.inf
    sizes[tree] = k + 1


@njit(cache=True)
def _steer(a, b, range_, out):
    """out = b if |b - a| <= range_ (returns True: reached), else the point range_ from a toward b."""
    d = 0.0
    for i in range(a.shape[0]):
        d += (b[i] - a[i]) ** 2
    d = math.sqrt(d)
    if d <= range_:
        out[:] = b
        return True
    t = range_ / d
    for i in range(a.shape[0]):
        out[i] = a[i] + t * (b[i] - a[i])
    return False


@njit(cache=True, nogil=True)
def rrt_connect_grow(nodes, cols, parents, radii, sizes, turn, rng, halton, growth, lower, upper, range_, step, iterations,
                     counts, link, stop, F, I, RF, RI, rwork):
    """Run up to `iterations` RRT-Connect iterations on the trees held in the arrays.

    nodes (2, cap, dof), parents (2, cap), sizes (2,): tree 0 from the start, tree 1 from the goal
    (cols (2, dof, cap): the nodes by joint, for the nearest-neighbour scan; radii (2, cap): their
    dynamic-domain radii); turn (1,): the tree that extends next unless the trees are unbalanced; rng
    (1,) uint64: the generator state; halton (2, dof): the shifts and bases of a randomised Halton
    sequence, the k-th iteration sampling its k-th point ((0, dof): uniform samples from rng instead);
    growth (4,): the dynamic domain's radius (inf: off), growth factor alpha and least radius, and the
    tree ratio r (0: the trees always take turns; else the smaller tree extends while the larger holds
    at least (1 + r) times its nodes, as VAMP balances them at r = 1); lower, upper,
    step (dof,): sampling box and the checker's joint steps; counts (3,): states evaluated, motions
    checked, iterations (added to); link (2,): the joined nodes of trees 0 and 1 when solved; stop
    (1,): another thread sets stop[0] to end the call at its next iteration (RAN_OUT). Runs without
    the GIL (a portfolio grows trees in several threads). (RF, RI, rwork): the C block kernel's world
    and this call's own work array (`collision._rake`; RI empty: the numba block kernel).
    Returns SOLVED, RAN_OUT (iterations used up) or TREE_FULL (grow the arrays and call again).
    """
    world = K.unpack_world(F, I)
    work = B.block_work(world)
    dof, cap = lower.shape[0], nodes.shape[1]
    sample = np.empty(dof)
    new = np.empty(dof)
    towards = np.empty(dof)
    dist = np.empty(cap)
    # an iteration adds at most one node to the extending tree and one per range step of the connect
    extent = 0.0
    for i in range(dof):
        extent += (upper[i] - lower[i]) ** 2
    room = int(math.ceil(math.sqrt(extent) / range_)) + 3
    for _ in range(iterations):
        if stop[0] != 0:
            return RAN_OUT
        if sizes[0] + room > cap or sizes[1] + room > cap:
            return TREE_FULL  # before the iteration starts, so the trees never depend on the capacity
        a = turn[0]
        if growth[3] > 0.0:  # balanced: the smaller tree extends while the larger is (1 + ratio) x its size
            small = 0 if sizes[0] <= sizes[1] else 1
            if sizes[1 - small] - sizes[small] >= growth[3] * sizes[small]:
                a = small
        b = 1 - a
        turn[0] = b
        counts[2] += 1
        if halton.shape[0] > 0:
            for i in range(dof):
                sample[i] = lower[i] + halton01(counts[2], halton[1, i], halton[0, i]) * (upper[i] - lower[i])
        else:
            for i in range(dof):
                sample[i] = lower[i] + uniform01(rng) * (upper[i] - lower[i])
        near = _nearest(cols[a], sizes[a], sample, dist)
        radius = radii[a, near]
        if radius < math.sqrt(dist[near]):
            continue  # outside the nearest node's dynamic domain
        _steer(nodes[a, near], sample, range_, new)
        if not _motion_valid(nodes[a, near], new, step, world, work, counts, RF, RI, rwork):
            if growth[0] < np.inf:  # the node's domain shrinks to the radius, then by alpha to the least radius
                radii[a, near] = growth[0] if radius == np.inf else max(radius * (1.0 - growth[1]), growth[2])
            continue
        if radius < np.inf:
            radii[a, near] = radius * (1.0 + growth[1])
        added = sizes[a]
        _add_node(nodes, cols, parents, radii, sizes, a, new, near)
        # connect tree b toward the new node, a step of range_ at a time
        while sizes[b] < cap:
            near_b = _nearest(cols[b], sizes[b], new, dist)
            reached = _steer(nodes[b, near_b], new, range_, towards)
            if not _motion_valid(nodes[b, near_b], towards, step, world, work, counts, RF, RI, rwork):
                break
            _add_node(nodes, cols, parents, radii, sizes, b, towards, near_b)
            if reached:
                link[a], link[b] = added, sizes[b] - 1
                return SOLVED
    return RAN_OUT


@njit(cache=True, inline="always")
def _motion_valid(a, b, step, world, work, counts, RF, RI, rwork):
    """The motion a -> b by the C block kernel where it serves this world (RI not empty), else by the
    numba block kernel (the same verdicts)."""
    if RI.shape[0] > 0:
        valid = R.motion_c(RF, RI, a, b, step, 0, counts, rwork)
        if valid >= 0:
            return valid == 1
    return B.motion_valid_block(a, b, step, False, world, work, counts)


@njit(cache=True)
def check_motion(a, b, step, F, I, RF, RI, rwork):
    """(valid, states evaluated) of the motion a -> b, as the compiled planners check it (`_motion_valid`)."""
    world = K.unpack_world(F, I)
    counts = np.zeros(2, dtype=np.int64)
    valid = _motion_valid(a, b, step, world, B.block_work(world), counts, RF, RI, np.empty_like(rwork))
    return valid, counts[0]


@njit(cache=True)
def shortcut_vertices(path, step, attempts, rng, counts, F, I, RF, RI, rwork):
    """Random vertex shortcuts of path (N, dof): `attempts` times, two random waypoints i < j - 1 are
    joined by a straight motion when it is valid (`_block.motion_valid_block`), dropping those between.
    Returns (the shortened path as an (M, dof) copy); counts (3,) gets the states and motions."""
    world = K.unpack_world(F, I)
    work = B.block_work(world)
    rwork = np.empty_like(rwork)  # this call's own (rwork is the template)
    out = path.copy()
    m = out.shape[0]
    for _ in range(attempts):
        if m < 3:
            break
        i, j = int(uniform01(rng) * m), int(uniform01(rng) * m)
        if i > j:
            i, j = j, i
        if j - i < 2:
            continue
        if _motion_valid(out[i], out[j], step, world, work, counts, RF, RI, rwork):
            gone = j - i - 1
            for k in range(j, m):
                out[k - gone] = out[k]
            m -= gone
    return out[:m].copy()


@njit(cache=True)
def new_trees(start, goal, capacity):
    """The arrays of two trees holding their roots start and goal (dof,): (nodes (2, capacity, dof),
    cols (2, dof, capacity), parents (2, capacity), radii (2, capacity), sizes (2,)); the entries past
    each tree's size are written when a node is added (`_add_node`), never read before. One compiled
    call: a plan's fixed cost."""
    dof = start.shape[0]
    nodes, cols = np.empty((2, capacity, dof)), np.empty((2, dof, capacity))
    parents, radii = np.empty((2, capacity), dtype=np.int64), np.empty((2, capacity))
    sizes = np.zeros(2, dtype=np.int64)
    _add_node(nodes, cols, parents, radii, sizes, 0, start, -1)
    _add_node(nodes, cols, parents, radii, sizes, 1, goal, -1)
    return nodes, cols, parents, radii, sizes


@njit(cache=True)
def joined_path(nodes, parents, link):
    """Start -> the joined nodes link (2,) -> goal: the branch of tree 0 to link[0], then tree 1's
    from link[1] to its root, the joined state once (both trees hold it) (N, dof)."""
    n0, node = 0, link[0]
    while node >= 0:
        n0, node = n0 + 1, parents[0, node]
    n1, node = 0, link[1]
    while node >= 0:
        n1, node = n1 + 1, parents[1, node]
    out = np.empty((n0 + n1 - 1, nodes.shape[2]))
    k, node = n0 - 1, link[0]
    while node >= 0:
        out[k] = nodes[0, node]
        k, node = k - 1, parents[0, node]
    k, node = n0, parents[1, link[1]]
    while node >= 0:
        out[k] = nodes[1, node]
        k, node = k + 1, parents[1, node]
    return out


class _Trees:
    """The two trees' arrays (tree 0 from the start, tree 1 from the goal) and the generator state."""

    def __init__(self, start: np.ndarray, goal: np.ndarray, seed: int, capacity: int, halton: bool = False):
        #: nodes and the nodes by joint (the nearest-neighbour scan's), parents, dynamic-domain radii, sizes
        self.nodes, self.cols, self.parents, self.radii, self.sizes = new_trees(start, goal, capacity)
        self.turn = np.zeros(1, dtype=np.int64)
        self.rng = np.array([seed], dtype=np.uint64)
        dof = len(start)
        #: the Halton sequence's shifts (drawn first from the seed's generator) and bases, or (0, dof): uniform
        self.halton = (np.array([[uniform01(self.rng) for _ in range(dof)], halton_bases(dof)]) if halton
                       else np.zeros((0, dof)))
        self.link = np.full(2, -1, dtype=np.int64)

    def double(self) -> None:
        """Twice the capacity, the trees kept."""
        cap = self.nodes.shape[1]
        nodes = np.zeros((2, 2 * cap, self.nodes.shape[2]))
        cols = np.zeros((2, self.nodes.shape[2], 2 * cap))
        radii = np.full((2, 2 * cap), np.inf)
        parents = np.full((2, 2 * cap), -1, dtype=np.int64)
        nodes[:, :cap], cols[:, :, :cap], radii[:, :cap], parents[:, :cap] = self.nodes, self.cols, self.radii, self.parents
        self.nodes, self.cols, self.radii, self.parents = nodes, cols, radii, parents

    def path(self) -> np.ndarray:
        """Start -> joined node -> goal (the joined node once: both trees hold it)."""
        return joined_path(self.nodes, self.parents, self.link)


# --------------------------------------------------------------------------- the planner
class NativeRRTConnect(BasePlanner):
    """RRT-Connect compiled end to end (numba) on the fast backend: no Python per iteration."""

    name = "rrt_connect_native"
    Options = NativeRRTConnectOptions
    retries_invalid_paths = True
    compiled = True

    def __init__(self, context, options=None):
        super().__init__(context, options)
        require_compiled_world(self)
        fresh_cache()
        self._lower = np.ascontiguousarray(self.robot.lower, dtype=float)
        self._upper = np.ascontiguousarray(self.robot.upper, dtype=float)
        extent = float(np.linalg.norm(self._upper - self._lower))
        self.range = float(self.options.range) if self.options.range is not None else 0.2 * extent
        self._step = np.ascontiguousarray(self.checker.joint_steps, dtype=float)
        o = self.options
        self._growth = np.array([o.dynamic_domain_radius if o.dynamic_domain_radius is not None else np.inf,
                                 o.dynamic_domain_alpha, o.dynamic_domain_min_radius, o.tree_ratio if o.balance else 0.0])
        home = np.asarray(self.robot.home, dtype=float)  # compile or load the kernel now, not in a plan
        warm = _Trees(home, home, 0, 2)
        self._run(warm, 1, np.zeros(3, dtype=np.int64))
        warm.link[:] = 0
        warm.path()
        check_motion(home, home, self._step, *self.checker.compiled_world, *c_world(self.checker))

    def _run(self, trees: _Trees, iterations: int, counts: np.ndarray, stop: np.ndarray | None = None,
             rwork: np.ndarray | None = None) -> int:
        F, I = self.checker.compiled_world
        RF, RI, shared = c_world(self.checker)
        stop = np.zeros(1, dtype=np.int64) if stop is None else stop
        return int(rrt_connect_grow(trees.nodes, trees.cols, trees.parents, trees.radii, trees.sizes, trees.turn, trees.rng,
                                    trees.halton, self._growth, self._lower,
                                    self._upper, self.range, self._step, iterations, counts, trees.link, stop, F, I,
                                    RF, RI, np.empty_like(shared) if rwork is None else rwork))

    def _direct(self, start: np.ndarray, goal: np.ndarray) -> SolveOutcome | None:
        """The path [start, goal] where the straight motion is valid, at the planning resolution (counted
        on the checker) and at the fine one, else None."""
        t0 = time.perf_counter()
        direct, evaluated = check_motion(start, goal, self._step, *self.checker.compiled_world, *c_world(self.checker))
        self.checker.count_checks(int(evaluated), 1, time.perf_counter() - t0)
        if not direct:
            return None
        path = np.array([start, goal])
        check = self.context.validate_path(path, start, goal)
        if not check.valid:
            return None  # a straight motion that grazes between its checked states is no shortcut to take
        return SolveOutcome(PlanStatus.SOLVED, path=path, iterations=0, check=check,
                            details={"range": self.range, "tree_sizes": [1, 1], "batches": 0, "direct": True},
                            message="solved by the straight motion start -> goal")

    def _grow(self, start: np.ndarray, goal: np.ndarray, deadline: float, seed: int,
              stop: np.ndarray) -> tuple[int, _Trees, np.ndarray, int, float]:
        """Grow the two trees in batches until solved, the deadline, the iteration limit or `stop`:
        (code, trees, counts (states, motions, iterations), batches, kernel seconds)."""
        trees = _Trees(start, goal, seed, INITIAL_NODES, self.options.sampler == "halton")
        counts = np.zeros(3, dtype=np.int64)  # states evaluated, motions checked, iterations
        rwork = np.zeros_like(c_world(self.checker)[2])  # this thread's own
        limit = self.options.max_iterations
        batch, batches, kernel_s, code = FIRST_BATCH, 0, 0.0, RAN_OUT
        while stop[0] == 0:
            if limit is not None:
                batch = min(batch, limit - int(counts[2]))
                if batch <= 0:
                    break
            done_before = int(counts[2])
            t0 = time.perf_counter()
            code = self._run(trees, batch, counts, stop, rwork)
            now = time.perf_counter()
            kernel_s += now - t0
            batches += 1
            if code == SOLVED or now >= deadline:
                break
            if code == TREE_FULL:
                trees.double()
                continue
            batch = next_batch((now - t0) / max(1, int(counts[2]) - done_before), now, deadline, 10**6)
        return code, trees, counts, batches, kernel_s

    def _outcome(self, code: int, trees: _Trees, iterations: int, details: dict) -> SolveOutcome:
        if code == SOLVED:
            return SolveOutcome(PlanStatus.SOLVED, path=trees.path(), iterations=iterations, details=details,
                                message=f"solved in {iterations} iterations (trees of {trees.sizes[0]} and "
                                        f"{trees.sizes[1]} nodes)")
        limit = self.options.max_iterations
        why = "iteration limit" if limit is not None and iterations >= limit else "time limit"
        return SolveOutcome(PlanStatus.TIMEOUT, iterations=iterations, details=details,
                            message=f"{why} reached after {iterations} iterations without a path")

    def _solve(self, start: np.ndarray, goal: np.ndarray, deadline: float, seed: int) -> SolveOutcome:
        direct = self._direct(start, goal)
        if direct is not None:
            return direct
        code, trees, counts, batches, kernel_s = self._grow(start, goal, deadline, seed, np.zeros(1, dtype=np.int64))
        self.checker.count_checks(counts[0], counts[1], kernel_s)
        details = {"range": self.range, "tree_sizes": [int(v) for v in trees.sizes], "batches": batches,
                   "kernel_time_s": kernel_s, "direct": False}
        return self._outcome(code, trees, int(counts[2]), details)


@dataclass(frozen=True)
class PortfolioOptions(NativeRRTConnectOptions):
    """`rrt_connect_native` in `threads` threads at once, each with its own seed (derived from the
    plan's seed and the thread's index); the first solution wins and stops the others."""

    threads: int = option(2, "int", low=1, high=64)


def thread_seed(seed: int, thread: int) -> int:
    """The seed of a portfolio's thread: the plan's seed for thread 0, a splitmix64 step of it for the rest."""
    if thread == 0:
        return seed
    z = (seed + thread * 0x9E3779B97F4A7C15) & 0xFFFFFFFFFFFFFFFF
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & 0xFFFFFFFFFFFFFFFF
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & 0xFFFFFFFFFFFFFFFF
    return z ^ (z >> 31)


class PortfolioRRTConnect(NativeRRTConnect):
    """A parallel portfolio of compiled RRT-Connect runs (numba, no GIL): `threads` seeds race, the
    first solution wins, the others stop at their next iteration and every thread is joined before
    `plan` returns. Which thread wins depends on timing, so the result is not reproducible from its
    seed (`details['winner']` says which seed won). For the tail of the planning-time distribution."""

    name = "rrt_connect_portfolio"
    Options = PortfolioOptions
    reproducible = False

    def _solve(self, start: np.ndarray, goal: np.ndarray, deadline: float, seed: int) -> SolveOutcome:
        direct = self._direct(start, goal)
        if direct is not None:
            return direct
        n = self.options.threads
        seeds = [thread_seed(seed, k) for k in range(n)]
        stop = np.zeros(1, dtype=np.int64)
        results: list = [None] * n
        winner: list[int] = []
        lock = threading.Lock()

        def race(k: int) -> None:
            try:
                results[k] = self._grow(start, goal, deadline, seeds[k], stop)
            except BaseException as exc:  # recorded; the other threads go on
                results[k] = exc
            with lock:
                if isinstance(results[k], tuple) and results[k][0] == SOLVED and not winner:
                    winner.append(k)
                    stop[0] = 1

        threads = [threading.Thread(target=race, args=(k,), name=f"{self.name}-{k}", daemon=True) for k in range(n)]
        try:
            for t in threads:
                t.start()
            for t in threads:
                t.join()
        finally:  # an interrupted join (Ctrl-C) still stops and joins every thread
            stop[0] = 1
            for t in threads:
                if t.is_alive():
                    t.join()
        failures = [r for r in results if not isinstance(r, tuple)]
        if len(failures) == n:
            raise failures[0]
        done = [r for r in results if isinstance(r, tuple)]
        states = sum(int(r[2][0]) for r in done)
        motions = sum(int(r[2][1]) for r in done)
        iterations = sum(int(r[2][2]) for r in done)
        self.checker.count_checks(states, motions, max(r[4] for r in done))
        best = winner[0] if winner else 0
        code, trees = (results[best][0], results[best][1]) if winner else (RAN_OUT, done[0][1])
        details = {"range": self.range, "threads": n, "thread_seeds": seeds, "winner": best if winner else None,
                   "winner_seed": seeds[best] if winner else None, "tree_sizes": [int(v) for v in trees.sizes],
                   "iterations_per_thread": [int(r[2][2]) if isinstance(r, tuple) else None for r in results],
                   "direct": False}
        return self._outcome(code, trees, iterations, details)
