"""Grid A* in configuration space, as Van Henten et al. (2003) describe it.

- A fixed grid over the configuration space: `resolution_deg` per revolute joint (default 5 deg),
  `slide_step_m` per prismatic joint (default 0.05 m), optionally bounded to a box inside the limits.
- Start and goal snap to the nearest valid grid nodes; the exact start and goal connect to them by
  checked segments.
- Orthogonal expansion: the 2 x dof successors of a node differ by one grid step in one joint.
  Costs and the heuristic live in a scaled space where every grid step has length
  `resolution_deg` in radians (slide metres are scaled by that ratio): c(n, n') = one step,
  h = Euclidean distance to the goal node (optimistic, consistent).
- OPEN and CLOSED lists as in Pearl (1984): the node of least f moves from OPEN to CLOSED; a
  successor keeps the pointer of least g; a CLOSED node whose pointer changes is reopened.
- Lazy collision checking: a successor is checked (node and edge, with the shared checker) when it
  is generated; a colliding one never enters OPEN.
- Ends with success at the goal, `no_solution` when OPEN empties (complete at the grid's
  resolution), or `timeout` at the time or iteration limit.
- `direction='backward'` searches from the goal to the start (the path is returned start -> goal).
"""

from __future__ import annotations

import heapq
import itertools
import math
import time
from dataclasses import dataclass

import numpy as np

from .._context import PlanningContext
from .._robot import JOINT_LIMIT_TOLERANCE
from ._base import BasePlanner, SolveOutcome
from ._options import Options, PlannerOptionError, option
from ._result import PlanStatus

Node = tuple[int, ...]


@dataclass(frozen=True)
class AStarOptions(Options):
    """Options of grid A*.

    resolution_deg : grid step of revolute joints, in degrees.
    slide_step_m : grid step of prismatic joints, in metres.
    direction : 'forward' (start -> goal) or 'backward' (goal -> start).
    grid_lower, grid_upper : optional box inside the joint limits that bounds the grid (dof values
        each, rad / m); None uses the joint limits.
    max_iterations : stop with timeout after this many nodes moved to CLOSED (None: no limit).
    record_nodes : keep the expanded and rejected nodes in `result.details` (for figures).
    """

    resolution_deg: float = option(5.0, "float", low=0.0, high=90.0, low_open=True, unit="deg")
    slide_step_m: float = option(0.05, "float", low=0.0, high=1.0, low_open=True, unit="m")
    direction: str = option("forward", "text", choices=("forward", "backward"))
    grid_lower: tuple[float, ...] | None = option(None, "floats")
    grid_upper: tuple[float, ...] | None = option(None, "floats")
    max_iterations: int | None = option(None, "int", low=1)
    record_nodes: bool = option(True, "bool")


class ConfigurationGrid:
    """A regular grid over a box of configuration space.

    Node k along joint j sits at `lower[j] + k * step[j]`, k = 0 .. shape[j] - 1.
    `unit` is the scaled length of one step along any joint (radians of the revolute step).
    """

    def __init__(self, lower: np.ndarray, upper: np.ndarray, step: np.ndarray, unit: float):
        self.lower = np.asarray(lower, dtype=float)
        self.step = np.asarray(step, dtype=float)
        self.shape = tuple(int(math.floor((u - l) / s + 1e-9)) + 1
                           for l, u, s in zip(self.lower, np.asarray(upper, dtype=float), self.step))
        self.unit = float(unit)
        self.dof = len(self.shape)

    @property
    def size(self) -> int:
        """Number of grid nodes."""
        return int(np.prod(self.shape, dtype=float))

    def configuration(self, node: Node) -> np.ndarray:
        """Joint values (dof,) of a node."""
        return self.lower + np.asarray(node, dtype=float) * self.step

    def nearest(self, q: np.ndarray) -> Node:
        """The node nearest to `q` (clipped into the grid)."""
        k = np.rint((np.asarray(q, dtype=float) - self.lower) / self.step).astype(int)
        return tuple(int(v) for v in np.clip(k, 0, np.array(self.shape) - 1))

    def nearby(self, q: np.ndarray) -> list[Node]:
        """The corners of the grid cell around `q`, nearest first (candidates for snapping)."""
        x = (np.asarray(q, dtype=float) - self.lower) / self.step
        lo = np.clip(np.floor(x).astype(int), 0, np.array(self.shape) - 1)
        hi = np.clip(lo + 1, 0, np.array(self.shape) - 1)
        corners = {tuple(int(v) for v in c) for c in itertools.product(*zip(lo, hi))}
        return sorted(corners, key=lambda n: (float(np.sum((np.asarray(n) - x) ** 2)), n))

    def successors(self, node: Node) -> list[Node]:
        """The orthogonal neighbours (at most 2 x dof) inside the grid."""
        out = []
        for j in range(self.dof):
            for d in (-1, 1):
                k = node[j] + d
                if 0 <= k < self.shape[j]:
                    out.append(node[:j] + (k,) + node[j + 1:])
        return out

    def distance(self, a: Node, b: Node) -> float:
        """Euclidean distance between two nodes in the scaled space."""
        return self.unit * math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)))


class GridAStar(BasePlanner):
    """Grid A* in configuration space (Van Henten et al. 2003), complete at its grid resolution."""

    name = "astar"
    Options = AStarOptions

    def __init__(self, context: PlanningContext, options: AStarOptions | None = None):
        super().__init__(context, options)
        self.grid = self._make_grid()

    def _make_grid(self) -> ConfigurationGrid:
        o, r = self.options, self.robot
        lower = r.lower if o.grid_lower is None else np.array(o.grid_lower)
        upper = r.upper if o.grid_upper is None else np.array(o.grid_upper)
        for name, bound in (("grid_lower", lower), ("grid_upper", upper)):
            if bound.shape != (r.dof,):
                raise PlannerOptionError(f"planner 'astar': {name} needs {r.dof} values, got {bound.size}")
        if np.any(lower < r.lower - JOINT_LIMIT_TOLERANCE) or np.any(upper > r.upper + JOINT_LIMIT_TOLERANCE) \
                or np.any(lower >= upper):
            raise PlannerOptionError("planner 'astar': the grid box must lie inside the joint limits with "
                                     "grid_lower < grid_upper")
        unit = math.radians(o.resolution_deg)
        step = np.array([o.slide_step_m if t == "prismatic" else unit for t in r.joint_types])
        return ConfigurationGrid(lower, upper, step, unit)

    def _snap(self, q: np.ndarray, valid_node, toward_grid: bool) -> tuple[Node | None, str]:
        """The nearest valid node joined to `q` by a valid segment, or (None, why)."""
        for node in self.grid.nearby(q):
            if not valid_node(node):
                continue
            p = self.grid.configuration(node)
            ok = (self.checker.is_motion_valid(q, p) if toward_grid else self.checker.is_motion_valid(p, q))
            if ok:
                return node, ""
        return None, "no valid grid node of its cell can be joined to it by a collision-free segment"

    def _grid_ends(self, start: np.ndarray, goal: np.ndarray, validity: dict[Node, bool],
                   rejected: list[Node]) -> tuple[Node, Node] | SolveOutcome:
        """The grid nodes that start and goal snap to (`_snap`), or the `no_solution` outcome when one
        cannot be joined to the grid; the nodes checked on the way go into `validity` (and the invalid
        ones into `rejected` when nodes are recorded)."""
        grid, checker = self.grid, self.checker

        def valid_node(node: Node) -> bool:
            if node not in validity:
                validity[node] = checker.is_valid(grid.configuration(node))
                if not validity[node] and self.options.record_nodes:
                    rejected.append(node)
            return validity[node]

        start_node, why = self._snap(start, valid_node, toward_grid=True)
        if start_node is None:
            return SolveOutcome(PlanStatus.NO_SOLUTION, message=f"the start cannot be joined to the grid: {why}")
        goal_node, why = self._snap(goal, valid_node, toward_grid=False)
        if goal_node is None:
            return SolveOutcome(PlanStatus.NO_SOLUTION, message=f"the goal cannot be joined to the grid: {why}")
        return start_node, goal_node

    def _free_successors(self, q_n: np.ndarray, candidates: list[Node], validity: dict[Node, bool],
                         rejected: list[Node]) -> dict[Node, bool]:
        """Whether each candidate successor and the edge to it are collision-free.

        Each successor's node is checked once (its verdict cached in `validity`, the invalid ones
        appended to `rejected` when nodes are recorded), then the edges to the valid ones. On the fast
        backend the unknown nodes are one compiled call and the edges another; both backends count
        the states that a one-by-one check stopping at each edge's first invalid state evaluates, so
        `states_checked` means the same on both.
        """
        grid, checker = self.grid, self.checker
        unknown = [m for m in candidates if m not in validity]
        if unknown:
            verdicts = checker.is_valid_batch(np.array([grid.configuration(m) for m in unknown]))
            for m, ok in zip(unknown, verdicts):
                validity[m] = bool(ok)
                if not ok and self.options.record_nodes:
                    rejected.append(m)
        free = dict.fromkeys(candidates, False)
        nodes_free = [m for m in candidates if validity[m]]
        if not nodes_free:
            return free
        edges = checker.are_motions_valid(q_n, np.array([grid.configuration(m) for m in nodes_free]),
                                          check_end=False)
        free.update({m: bool(ok) for m, ok in zip(nodes_free, edges)})
        return free

    def _solve(self, start: np.ndarray, goal: np.ndarray, deadline: float, seed: int) -> SolveOutcome:
        grid, checker, o = self.grid, self.checker, self.options
        validity: dict[Node, bool] = {}
        rejected: list[Node] = []
        ends = self._grid_ends(start, goal, validity, rejected)
        if isinstance(ends, SolveOutcome):
            return ends
        start_node, goal_node = ends
        source, target = (start_node, goal_node) if o.direction == "forward" else (goal_node, start_node)

        g: dict[Node, float] = {source: 0.0}
        parent: dict[Node, Node | None] = {source: None}
        closed: set[Node] = set()
        tie = itertools.count()
        h0 = grid.distance(source, target)
        open_heap = [(h0, h0, next(tie), source)]
        expanded: list[Node] = []
        iterations, generated, reopened = 0, 1, 0
        eps = 1e-12 * grid.unit
        details = {"grid_shape": grid.shape, "grid_nodes": grid.size, "direction": o.direction,
                   "start_node": start_node, "goal_node": goal_node}

        def finish(status: PlanStatus, message: str, path=None) -> SolveOutcome:
            details.update(nodes_generated=generated, nodes_reopened=reopened, nodes_checked=len(validity))
            if o.record_nodes:
                details["expanded"] = np.array([grid.configuration(n) for n in expanded]).reshape(-1, grid.dof)
                details["rejected"] = np.array([grid.configuration(n) for n in rejected]).reshape(-1, grid.dof)
            return SolveOutcome(status, path, iterations, message, details)

        while open_heap:
            if time.perf_counter() > deadline:
                return finish(PlanStatus.TIMEOUT, f"time limit reached after {iterations} iterations "
                                                  f"({len(validity)} grid nodes checked)")
            if o.max_iterations is not None and iterations >= o.max_iterations:
                return finish(PlanStatus.TIMEOUT, f"iteration limit {o.max_iterations} reached")
            f, _, _, n = heapq.heappop(open_heap)
            if n in closed or f > g[n] + grid.distance(n, target) + eps:
                continue  # a stale OPEN entry: the node was improved or closed since it was pushed
            closed.add(n)
            iterations += 1
            if o.record_nodes:
                expanded.append(n)
            if n == target:
                nodes = [n]
                while parent[nodes[-1]] is not None:
                    nodes.append(parent[nodes[-1]])
                if o.direction == "forward":
                    nodes.reverse()
                path = [start] + [grid.configuration(k) for k in nodes] + [goal]
                path = [p for i, p in enumerate(path) if i == 0 or not np.allclose(p, path[i - 1], atol=1e-12)]
                details["cost"] = g[n]
                return finish(PlanStatus.SOLVED, f"grid path of {len(nodes)} nodes found after {iterations} "
                                                 f"iterations", np.array(path))
            q_n = grid.configuration(n)
            new_g = g[n] + grid.unit
            # (b) keep the pointer of least g: only successors it would improve are checked
            candidates = [m for m in grid.successors(n) if not (m in g and new_g >= g[m] - eps)]
            free = self._free_successors(q_n, candidates, validity, rejected)
            for m in candidates:
                if not free[m]:
                    continue  # lazy collision checking: a colliding successor never enters OPEN
                if m not in g:
                    generated += 1
                g[m], parent[m] = new_g, n
                if m in closed:  # (c) the pointer changed: reopen
                    closed.discard(m)
                    reopened += 1
                h = grid.distance(m, target)
                heapq.heappush(open_heap, (new_g + h, h, next(tie), m))
        return finish(PlanStatus.NO_SOLUTION, f"no solution at this grid resolution: OPEN is empty after "
                                              f"{iterations} iterations ({len(validity)} grid nodes checked, "
                                              f"{len(closed)} reachable)")
