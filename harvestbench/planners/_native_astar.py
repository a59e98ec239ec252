"""`astar_native`: the paper's grid A* compiled (numba), and the textbook ways beyond it.

With the faithful options (`heuristic='euclidean'`, `weight=1`, one direction) it is `astar`
(`_astar.py`, the readable reference) step for step: the same grid, snapping, orthogonal expansion,
OPEN ordered by (f, h, insertion), stale entries skipped, the pointer of least g kept, CLOSED nodes
reopened, successors checked lazily (node once, then the edge, to its first invalid state); so the
same iterations, states checked and path. Nodes are integer ids (mixed radix over the grid) in an
open-addressing hash table; OPEN is a binary heap; Python only starts batches of iterations until the
time limit and grows the tables when they fill.

Beyond the paper (each labelled in the planner's details and in tables by its options):
- `heuristic='manhattan'`: the exact cost-to-go of the orthogonal grid without obstacles (admissible
  and consistent for unit steps, and larger than the Euclidean one, so fewer nodes are expanded);
- `weight` w > 1: weighted A*, f = g + w h; its path costs at most w times the optimum (the bound is
  reported as `cost_bound`);
- `bidirectional`: a search from each end, taking turns; they stop once the best meeting path costs
  no more than the larger of the two OPEN minima (optimal for w = 1 and a consistent heuristic).
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np
from numba import njit

from ..collision import _kernels as K
from .._numba_cache import drop_stale_cache_once
from ._astar import AStarOptions, GridAStar
from ._compiled import next_batch, require_compiled_world
from ._base import SolveOutcome
from ._options import PlannerOptionError, option
from ._result import PlanStatus


def fresh_cache() -> None:
    """Before this module's first compile in a process: its cached kernels go where the collision
    kernels they are compiled with are newer (numba checks only this file)."""
    drop_stale_cache_once(__file__, K.__file__, what="the compiled A*'s kernels")


RAN_OUT, SOLVED, NO_SOLUTION, GROW_TABLE, GROW_HEAP, GROW_LOG = 0, 1, 2, 3, 4, 5
UNKNOWN, VALID, INVALID = 0, 1, 2
EUCLIDEAN, MANHATTAN = 0, 1
HEURISTICS = {"euclidean": EUCLIDEAN, "manhattan": MANHATTAN}
FIRST_BATCH = 64
#: the most grid nodes a node id can address (ids are int64)
MAX_GRID_NODES = 2 ** 62


@dataclass(frozen=True)
class NativeAStarOptions(AStarOptions):
    """Options of compiled grid A*: those of `astar`, and beyond the paper: heuristic ('euclidean',
    the paper's, or 'manhattan'), weight (>= 1: weighted A*, cost within weight x optimum),
    bidirectional (a search from each end)."""

    heuristic: str = option("euclidean", "text", choices=tuple(HEURISTICS))
    weight: float = option(1.0, "float", low=1.0, high=100.0)
    bidirectional: bool = option(False, "bool")

    @property
    def faithful(self) -> bool:
        """Whether these are the paper's settings."""
        return self.heuristic == "euclidean" and self.weight == 1.0 and not self.bidirectional


# --------------------------------------------------------------------------- hash table of nodes
@njit(cache=True)
def _slot_of(keys, key):
    """The slot of `key` in the open-addressing table `keys` (-1: empty), or the empty slot where it
    would go (linear probing from a Fibonacci hash; the table is a power of two, at most half full)."""
    mask = keys.shape[0] - 1
    i = int((np.uint64(key) * np.uint64(0x9E3779B97F4A7C15)) >> np.uint64(20)) & mask
    while keys[i] != -1 and keys[i] != key:
        i = (i + 1) & mask
    return i


@njit(cache=True)
def _insert(keys, count, key):
    """The slot of `key`, inserting it when absent (count (1,) is the number of keys)."""
    i = _slot_of(keys, key)
    if keys[i] == -1:
        keys[i] = key
        count[0] += 1
    return i


@njit(cache=True)
def rehash(keys, valid, g, parent, closed, heap_slot, log):
    """The tables at twice the size, every slot reference (parents, heaps, log) mapped to the new slots;
    also returns `where` (old slot -> new slot)."""
    cap = keys.shape[0]
    new_keys = np.full(2 * cap, -1, dtype=np.int64)
    where = np.full(cap, -1, dtype=np.int64)
    count = np.zeros(1, dtype=np.int64)
    for i in range(cap):
        if keys[i] != -1:
            where[i] = _insert(new_keys, count, keys[i])
    new_valid = np.zeros(2 * cap, dtype=np.int8)
    new_g = np.full((2, 2 * cap), np.inf)
    new_parent = np.full((2, 2 * cap), -1, dtype=np.int64)
    new_closed = np.zeros((2, 2 * cap), dtype=np.bool_)
    for i in range(cap):
        j = where[i]
        if j < 0:
            continue
        new_valid[j] = valid[i]
        for d in range(2):
            new_g[d, j] = g[d, i]
            new_parent[d, j] = where[parent[d, i]] if parent[d, i] >= 0 else -1
            new_closed[d, j] = closed[d, i]
    for d in range(2):
        for k in range(heap_slot.shape[1]):
            if heap_slot[d, k] >= 0:
                heap_slot[d, k] = where[heap_slot[d, k]]
    for k in range(log.shape[0]):
        if log[k, 0] >= 0:
            log[k, 0] = where[log[k, 0]]
    return new_keys, new_valid, new_g, new_parent, new_closed, where


# --------------------------------------------------------------------------- OPEN: binary heaps
@njit(cache=True)
def _less(hf, hh, hs, d, a, b):
    """Whether heap entry a orders before b: (f, h, insertion) as `astar`'s heapq tuples."""
    if hf[d, a] != hf[d, b]:
        return hf[d, a] < hf[d, b]
    if hh[d, a] != hh[d, b]:
        return hh[d, a] < hh[d, b]
    return hs[d, a] < hs[d, b]


@njit(cache=True)
def _swap(hf, hh, hs, hn, d, a, b):
    hf[d, a], hf[d, b] = hf[d, b], hf[d, a]
    hh[d, a], hh[d, b] = hh[d, b], hh[d, a]
    hs[d, a], hs[d, b] = hs[d, b], hs[d, a]
    hn[d, a], hn[d, b] = hn[d, b], hn[d, a]


@njit(cache=True)
def _push(hf, hh, hs, hn, size, d, f, h, seq, slot):
    k = size[d]
    size[d] += 1
    hf[d, k], hh[d, k], hs[d, k], hn[d, k] = f, h, seq, slot
    while k > 0:
        up = (k - 1) // 2
        if not _less(hf, hh, hs, d, k, up):
            break
        _swap(hf, hh, hs, hn, d, k, up)
        k = up


@njit(cache=True)
def _pop(hf, hh, hs, hn, size, d):
    """Remove the least entry of heap d; returns (f, h, slot)."""
    f, h, slot = hf[d, 0], hh[d, 0], hn[d, 0]
    size[d] -= 1
    last = size[d]
    if last > 0:
        _swap(hf, hh, hs, hn, d, 0, last)
        k = 0
        while True:
            child = 2 * k + 1
            if child >= last:
                break
            if child + 1 < last and _less(hf, hh, hs, d, child + 1, child):
                child += 1
            if not _less(hf, hh, hs, d, child, k):
                break
            _swap(hf, hh, hs, hn, d, child, k)
            k = child
    hn[d, last] = -1
    return f, h, slot


# --------------------------------------------------------------------------- the search
@njit(cache=True)
def _heuristic(key, target, strides, shape, unit, kind):
    """h of a node toward `target` (both ids) in the scaled space: Euclidean or Manhattan steps x unit."""
    total = 0
    for j in range(strides.shape[0]):
        a = (key // strides[j]) % shape[j]
        b = (target // strides[j]) % shape[j]
        if kind == EUCLIDEAN:
            total += (a - b) * (a - b)
        else:
            total += abs(a - b)
    return unit * math.sqrt(total) if kind == EUCLIDEAN else unit * total


@njit(cache=True)
def astar_grow(tables, heaps, ends, setup, counters, best, iterations, F, I):
    """Run up to `iterations` expansions (moves to CLOSED) of the search held in the arrays.

    tables = (keys (C,), count (1,), valid (C,) int8, g (2, C), parent (2, C) slots, closed (2, C),
    log (L, 2): expanded (slot, 0) and rejected (slot, 1) nodes in order, log_count (1,)).
    heaps = (f, h, seq, slot) (2, H) each, size (2,), next_seq (2,). ends (2,): the source and target
    slots (direction 0 searches source -> target; direction 1, when bidirectional, target -> source).
    setup = (lower, step (dof,) of the grid, shape, strides (dof,) int64, unit, heuristic, weight,
    bidirectional, joint steps (dof,) of the checker, record). counters (6,): iterations, generated,
    reopened, states evaluated, motions checked, turn. best (2,): cost of the best meeting path and
    its slot (bidirectional). Returns SOLVED, NO_SOLUTION, RAN_OUT or GROW_* (grow that and call again).
    """
    keys, count, valid, g, parent, closed, log, log_count = tables
    hf, hh, hs, hn, size, next_seq = heaps
    lower, step, shape, strides, unit, kind, weight, bidirectional, joint_step, record = setup
    world = K.unpack_world(F, I)
    work = K.work_arrays(world)
    dof = lower.shape[0]
    eps = 1e-12 * unit
    n_max = 1
    for j in range(dof):
        n_max = max(n_max, int(math.ceil(step[j] / joint_step[j] - 1e-9)) + 1)
    buffers = K.motion_buffers(n_max, dof)
    Q, out = buffers[0], buffers[1]
    q_n = np.empty(dof)
    q_m = np.empty(dof)
    directions = 2 if bidirectional else 1
    for _ in range(iterations):
        if 2 * (count[0] + 2 * dof) > keys.shape[0]:
            return GROW_TABLE
        if size[0] + 2 * dof > hf.shape[1] or size[1] + 2 * dof > hf.shape[1]:
            return GROW_HEAP
        if record and log_count[0] + 2 * dof + 1 > log.shape[0]:
            return GROW_LOG
        d = counters[5] if bidirectional else 0
        if bidirectional:
            counters[5] = 1 - d
            if best[0] < np.inf:  # stop once no open path can beat the best meeting
                top = 0.0
                for e in range(2):
                    if size[e] > 0:
                        top = max(top, hf[e, 0])
                if size[0] == 0 or size[1] == 0 or best[0] <= top + eps:
                    return SOLVED
        target = keys[ends[1 - d]]  # direction 0 searches toward ends[1], direction 1 toward ends[0]
        # pop the least live OPEN entry of direction d
        slot = -1
        while size[d] > 0:
            f, h, s = _pop(hf, hh, hs, hn, size, d)
            if closed[d, s] or f > g[d, s] + weight * _heuristic(keys[s], target, strides, shape, unit, kind) + eps:
                continue  # stale: improved or closed since it was pushed
            slot = s
            break
        if slot < 0:
            return SOLVED if best[0] < np.inf else NO_SOLUTION
        closed[d, slot] = True
        counters[0] += 1
        if record:
            log[log_count[0], 0], log[log_count[0], 1] = slot, 0
            log_count[0] += 1
        key = keys[slot]
        if not bidirectional and key == target:
            best[0], best[1] = g[d, slot], slot
            return SOLVED
        for j in range(dof):
            q_n[j] = lower[j] + ((key // strides[j]) % shape[j]) * step[j]
        new_g = g[d, slot] + unit
        for j in range(dof):
            k_j = (key // strides[j]) % shape[j]
            for delta in (-1, 1):
                if not 0 <= k_j + delta < shape[j]:
                    continue
                m_key = key + delta * strides[j]
                m = _insert(keys, count, m_key)
                if g[d, m] < np.inf and new_g >= g[d, m] - eps:
                    continue  # the pointer of least g is kept: no check needed
                for i in range(dof):
                    q_m[i] = q_n[i]
                q_m[j] = lower[j] + (k_j + delta) * step[j]  # as the grid places a node
                if valid[m] == UNKNOWN:
                    Q[0, :] = q_m
                    K.validity_into(Q[:1], True, out[:1], world, work)
                    counters[3] += 1
                    valid[m] = VALID if out[0] else INVALID
                    if not out[0] and record:
                        log[log_count[0], 0], log[log_count[0], 1] = m, 1
                        log_count[0] += 1
                if valid[m] == INVALID:
                    continue
                # the edge, end excluded (the node is valid), to its first invalid state
                if not K.motion_valid_into(q_n, q_m, joint_step, True, world, work, buffers, counters[3:5]):
                    continue
                if g[d, m] == np.inf:
                    counters[1] += 1
                g[d, m], parent[d, m] = new_g, slot
                if closed[d, m]:
                    closed[d, m] = False
                    counters[2] += 1
                h_m = _heuristic(m_key, target, strides, shape, unit, kind)
                _push(hf, hh, hs, hn, size, d, new_g + weight * h_m, h_m, next_seq[d], m)
                next_seq[d] += 1
                if bidirectional and g[1 - d, m] < np.inf and new_g + g[1 - d, m] < best[0]:
                    best[0], best[1] = new_g + g[1 - d, m], m
    return RAN_OUT


@njit(cache=True)
def insert_nodes(keys, count, valid, node_keys, verdicts):
    """Put nodes (ids) with known verdicts (VALID / INVALID / UNKNOWN) into the table; returns their slots."""
    slots = np.empty(node_keys.shape[0], dtype=np.int64)
    for i in range(node_keys.shape[0]):
        slots[i] = _insert(keys, count, node_keys[i])
        if verdicts[i] != UNKNOWN:
            valid[slots[i]] = verdicts[i]
    return slots


class _Search:
    """The arrays of one search: node table, OPEN heaps, log of expanded and rejected nodes."""

    def __init__(self, capacity: int = 1 << 14, heap: int = 1 << 12, log: int = 1 << 12):
        self.keys = np.full(capacity, -1, dtype=np.int64)
        self.count = np.zeros(1, dtype=np.int64)
        self.valid = np.zeros(capacity, dtype=np.int8)
        self.g = np.full((2, capacity), np.inf)
        self.parent = np.full((2, capacity), -1, dtype=np.int64)
        self.closed = np.zeros((2, capacity), dtype=np.bool_)
        self.log = np.full((log, 2), -1, dtype=np.int64)
        self.log_count = np.zeros(1, dtype=np.int64)
        self.hf, self.hh = np.zeros((2, heap)), np.zeros((2, heap))
        self.hs = np.zeros((2, heap), dtype=np.int64)
        self.hn = np.full((2, heap), -1, dtype=np.int64)
        self.size = np.zeros(2, dtype=np.int64)
        self.next_seq = np.zeros(2, dtype=np.int64)
        self.ends = np.full(2, -1, dtype=np.int64)
        self.best = np.array([np.inf, -1.0])

    @property
    def tables(self):
        return self.keys, self.count, self.valid, self.g, self.parent, self.closed, self.log, self.log_count

    @property
    def heaps(self):
        return self.hf, self.hh, self.hs, self.hn, self.size, self.next_seq

    def grow(self, code: int) -> None:
        if code == GROW_TABLE:
            *tables, where = rehash(self.keys, self.valid, self.g, self.parent, self.closed, self.hn, self.log)
            self.keys, self.valid, self.g, self.parent, self.closed = tables
            self.ends = where[self.ends]
            if self.best[1] >= 0:
                self.best[1] = where[int(self.best[1])]
        elif code == GROW_HEAP:
            for name, fill in (("hf", 0.0), ("hh", 0.0), ("hs", 0), ("hn", -1)):
                old = getattr(self, name)
                new = np.full((2, 2 * old.shape[1]), fill, dtype=old.dtype)
                new[:, :old.shape[1]] = old
                setattr(self, name, new)
        else:
            new = np.full((2 * len(self.log), 2), -1, dtype=np.int64)
            new[:len(self.log)] = self.log
            self.log = new

    def branch(self, direction: int, slot: int) -> list[int]:
        """Node ids from `slot` back to the root of `direction`'s search."""
        out = []
        while slot >= 0:
            out.append(int(self.keys[slot]))
            slot = int(self.parent[direction, slot])
        return out


class NativeGridAStar(GridAStar):
    """Grid A* compiled (numba) on the fast backend, with Manhattan, weighted and bidirectional options.

    With the faithful options it is the paper's A* (`astar`) step for step (see the module docstring)."""

    name = "astar_native"
    Options = NativeAStarOptions
    compiled = True

    def __init__(self, context, options=None):
        super().__init__(context, options)
        require_compiled_world(self)
        fresh_cache()
        if self.grid.size >= MAX_GRID_NODES:
            raise PlannerOptionError(f"planner '{self.name}': a grid of {self.grid.size:.3g} nodes is more than "
                                     f"node ids can address ({MAX_GRID_NODES:.3g}); coarsen resolution_deg")
        shape = np.array(self.grid.shape, dtype=np.int64)
        self._shape = shape
        self._strides = np.array([int(np.prod(shape[j + 1:], dtype=float)) for j in range(len(shape))],
                                 dtype=np.int64)
        self._joint_steps = np.ascontiguousarray(self.checker.joint_steps, dtype=float)
        self._warm_up()

    def _id(self, node) -> int:
        return int(np.dot(np.asarray(node, dtype=np.int64), self._strides))

    def _node(self, key: int) -> tuple[int, ...]:
        return tuple(int(v) for v in (key // self._strides) % self._shape)

    def _setup(self):
        o, grid = self.options, self.grid
        return (np.ascontiguousarray(grid.lower), np.ascontiguousarray(grid.step), self._shape, self._strides,
                grid.unit, HEURISTICS[o.heuristic], float(o.weight), bool(o.bidirectional), self._joint_steps,
                bool(o.record_nodes))

    def _warm_up(self) -> None:
        """Compile or load the kernels now (a search of no iterations), not inside a plan."""
        search = _Search(16, 16, 16)
        slots = insert_nodes(search.keys, search.count, search.valid, np.zeros(1, dtype=np.int64),
                             np.zeros(1, dtype=np.int8))
        search.ends[:] = slots[0]
        F, I = self.checker.compiled_world
        astar_grow(search.tables, search.heaps, search.ends, self._setup(), np.zeros(6, dtype=np.int64), search.best,
                   0, F, I)
        search.grow(GROW_TABLE)
        search.grow(GROW_HEAP)
        _heuristic(0, 0, self._strides, self._shape, self.grid.unit, HEURISTICS[self.options.heuristic])

    def _solve(self, start: np.ndarray, goal: np.ndarray, deadline: float, seed: int) -> SolveOutcome:
        grid, checker, o = self.grid, self.checker, self.options
        validity: dict = {}
        rejected: list = []
        ends = self._grid_ends(start, goal, validity, rejected)
        if isinstance(ends, SolveOutcome):
            return ends
        start_node, goal_node = ends
        source, target = (start_node, goal_node) if o.direction == "forward" or o.bidirectional else (goal_node, start_node)
        search = _Search()
        known = list(validity)
        slots = insert_nodes(search.keys, search.count, search.valid,
                             np.array([self._id(n) for n in known] + [self._id(source), self._id(target)], dtype=np.int64),
                             np.array([VALID if validity[n] else INVALID for n in known] + [UNKNOWN, UNKNOWN], dtype=np.int8))
        search.ends[:] = slots[-2:]
        if o.bidirectional and search.ends[0] == search.ends[1]:  # start and goal on one node: met already
            search.best[:] = (0.0, search.ends[0])
        if o.record_nodes:
            where = dict(zip(known, slots[:len(known)]))
            for k, node in enumerate(rejected):
                search.log[k] = (where[node], 1)
            search.log_count[0] = len(rejected)
        for d, (a, b) in enumerate([(source, target), (target, source)][:2 if o.bidirectional else 1]):
            h0 = _heuristic(self._id(a), self._id(b), self._strides, self._shape, self.grid.unit,
                            HEURISTICS[o.heuristic])
            search.g[d, search.ends[d]] = 0.0
            search.hf[d, 0], search.hh[d, 0], search.hs[d, 0], search.hn[d, 0] = o.weight * h0, h0, 0, search.ends[d]
            search.size[d], search.next_seq[d] = 1, 1
        counters = np.zeros(6, dtype=np.int64)  # iterations, generated, reopened, states, motions, turn
        F, I = checker.compiled_world
        setup = self._setup()
        batch, kernel_s, code = FIRST_BATCH, 0.0, RAN_OUT
        while True:
            if o.max_iterations is not None:
                batch = min(batch, o.max_iterations - int(counters[0]))
                if batch <= 0:
                    break
            done = int(counters[0])
            t0 = time.perf_counter()
            code = int(astar_grow(search.tables, search.heaps, search.ends, setup, counters, search.best, batch, F, I))
            now = time.perf_counter()
            kernel_s += now - t0
            if code in (SOLVED, NO_SOLUTION):
                break
            if code in (GROW_TABLE, GROW_HEAP, GROW_LOG):
                search.grow(code)
                continue
            if now >= deadline:
                break
            batch = next_batch((now - t0) / max(1, int(counters[0]) - done), now, deadline, 10**7)
        checker.count_checks(counters[3], counters[4], kernel_s)
        return self._finish(search, code, counters, start, goal, start_node, goal_node, validity, kernel_s)

    def _finish(self, search: _Search, code: int, counters: np.ndarray, start, goal, start_node, goal_node,
                validity: dict, kernel_s: float | None = None) -> SolveOutcome:
        o, grid = self.options, self.grid
        iterations = int(counters[0])
        checked = int(np.count_nonzero(search.valid))
        details = {"grid_shape": grid.shape, "grid_nodes": grid.size, "direction": o.direction,
                   "start_node": start_node, "goal_node": goal_node, "nodes_generated": int(counters[1]) + 1,
                   "nodes_reopened": int(counters[2]), "nodes_checked": checked, "faithful": o.faithful,
                   "heuristic": o.heuristic, "weight": o.weight, "bidirectional": o.bidirectional,
                   "cost_bound": (o.weight if not o.bidirectional or o.weight == 1.0 else None),
                   "kernel_time_s": kernel_s}
        if o.record_nodes:
            log = search.log[:int(search.log_count[0])]
            for kind, name in ((0, "expanded"), (1, "rejected")):
                # node ids -> grid indices -> configurations, vectorised (a Python loop over millions of
                # nodes once made a 3 s search take 4.6 s)
                keys = search.keys[log[log[:, 1] == kind, 0]].astype(np.int64)
                nodes = (keys[:, None] // self._strides[None, :]) % self._shape[None, :]
                details[name] = (grid.lower[None, :] + nodes * grid.step[None, :]).reshape(-1, grid.dof)
        if code == NO_SOLUTION:
            return SolveOutcome(PlanStatus.NO_SOLUTION, None, iterations,
                                f"no solution at this grid resolution: OPEN is empty after {iterations} iterations "
                                f"({checked} grid nodes checked)", details)
        if code != SOLVED:
            limit = o.max_iterations is not None and iterations >= o.max_iterations
            return SolveOutcome(PlanStatus.TIMEOUT, None, iterations,
                                f"iteration limit {o.max_iterations} reached" if limit else
                                f"time limit reached after {iterations} iterations ({checked} grid nodes checked)",
                                details)
        meet = int(search.best[1])
        if o.bidirectional:
            ids = search.branch(0, meet)[::-1] + search.branch(1, meet)[1:]
        else:
            ids = search.branch(0, meet)
            if o.direction == "forward":
                ids.reverse()
        path = [start] + [grid.configuration(self._node(k)) for k in ids] + [goal]
        path = [p for i, p in enumerate(path) if i == 0 or not np.allclose(p, path[i - 1], atol=1e-12)]
        details["cost"] = float(search.best[0])
        return SolveOutcome(PlanStatus.SOLVED, np.array(path), iterations,
                            f"grid path of {len(ids)} nodes found after {iterations} iterations", details)
