"""Conservative sphere models of triangle meshes, for the fast backend (what VAMP and cuRobo fit by hand;
the fast backend tests them first and lets the mesh's convex hull decide where one touches).

`fit_spheres` cuts a mesh's triangles into small ones (no edge longer than `SUBDIVISION_EDGE_M`)
and covers each small triangle by one sphere (a sphere is convex: it then holds the whole piece), so
the spheres cover every point of the mesh's surface, the part python-fcl tests. Spheres are centred
inside the mesh: a candidate centre at depth d below the surface gets the radius d + `excess_m`, so
it bulges at most about `excess_m` out of the mesh (exactly so for a convex mesh); a greedy set cover
picks the candidates that hold the most pieces not yet held, and each chosen sphere then shrinks to
the farthest corner of the pieces it holds. Pieces that no interior sphere holds (thin or open parts)
get spheres around groups of them, split until they are at most `2 * excess_m` large. `excess_m`
trades sphere count against excess volume. Fits are cached per mesh in the process and on disk
(`$XDG_CACHE_HOME/harvestbench/spheres`, default `~/.cache`; `HARVESTBENCH_CACHE` overrides it).
"""

from __future__ import annotations

import hashlib
import heapq
import logging
import math
import os
import threading
from pathlib import Path

import numpy as np
from numba import njit

from .._geometry import Mesh
from .._limits import MAX_FIT_PIECES
from .._warm import progress

#: default bulge of a sphere out of its mesh [m] and most spheres per mesh (a robot's config can set
#: them: `sphere_fit: {excess_m, max_per_mesh}`). On the MotionBenchMaker-format test problems
#: (tests/data/mbm, postures with 1-100 mm of mesh clearance) the spheres alone keep 97.5 % of them
#: valid at 4 mm / 160 (~10 us a state), 99.2 % at 2 mm / 320 (~21 us), 93.3 % at 8 mm / 64 (~4 us);
#: with the convex hulls deciding all 100 %, at ~11 us whichever of these fits
SPHERE_EXCESS_M = 0.004
MAX_SPHERES = 160
#: triangles are cut to edges of at most this [m] before covering (small pieces give tight spheres)
SUBDIVISION_EDGE_M = 0.01
#: interior candidate centres: a grid of this many cells along the mesh's longest side
GRID_CELLS = 40
#: centring steps of each group sphere toward its points' smallest enclosing ball
BALL_STEPS = 40

#: bump when the fitting changes (cached fits of older versions are not read)
FIT_VERSION = 3

_CACHE: dict[tuple[str, float, int], tuple[np.ndarray, np.ndarray]] = {}
log = logging.getLogger(__name__)


def subdivide(corners: np.ndarray, edge_m: float) -> np.ndarray:
    """Triangles (T, 3, 3) cut into n x n similar pieces each (n from its longest edge), so that no
    piece has an edge longer than `edge_m` [m]; returns the pieces (S, 3, 3) (they tile each triangle)."""
    longest = np.max(np.linalg.norm(corners - np.roll(corners, 1, axis=1), axis=2), axis=1)
    n_of = np.maximum(1, np.ceil(longest / edge_m - 1e-12)).astype(int)
    pieces = []
    for n in np.unique(n_of):
        tri = corners[n_of == n]  # (K, 3, 3)
        a, b, c = tri[:, 0], tri[:, 1], tri[:, 2]
        u, w = (b - a) / n, (c - a) / n
        for i in range(n):
            for j in range(n - i):
                p = a + i * u + j * w
                pieces.append(np.stack([p, p + u, p + w], axis=1))  # upright piece
                if i + j < n - 1:
                    pieces.append(np.stack([p + u, p + u + w, p + w], axis=1))  # the inverted one beside it
    return np.concatenate(pieces)


def _bounding(points: np.ndarray, steps: int = BALL_STEPS) -> tuple[np.ndarray, float]:
    """A ball (centre (3,), radius [m]) that holds every point of `points` (N, 3): from the centre of
    their box, `steps` Badoiu-Clarkson steps toward the farthest point (the centre approaches that of
    the smallest enclosing ball); the radius is then the farthest distance, so the ball holds them all
    whatever the centre."""
    centre = 0.5 * (points.min(axis=0) + points.max(axis=0))
    best, best_radius = centre, math.inf
    for k in range(steps + 1):
        d2 = np.sum((points - centre) ** 2, axis=1)
        far = int(np.argmax(d2))
        radius = math.sqrt(float(d2[far]))
        if radius < best_radius:
            best, best_radius = centre, radius
        centre = centre + (points[far] - centre) / (k + 2)
    return best, _holding(best_radius)


def _holding(radius: float) -> float:
    """A radius [m] grown by rounding's worth, so that the points at `radius` are inside."""
    return radius * (1.0 + 1e-9) + 1e-12


@njit(cache=True)
def _sub(u, v):
    return (u[0] - v[0], u[1] - v[1], u[2] - v[2])


@njit(cache=True)
def _dot(u, v) -> float:
    return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]


@njit(cache=True)
def _less(u, s: float, v):
    return (u[0] - s * v[0], u[1] - s * v[1], u[2] - s * v[2])


@njit(cache=True)
def _triangle_distance(p, a, b, c) -> float:
    """Distance [m] from point `p` to the triangle `a`, `b`, `c` (3-tuples; Ericson's Voronoi regions)."""
    ab, ac, ap = _sub(b, a), _sub(c, a), _sub(p, a)
    d1, d2 = _dot(ab, ap), _dot(ac, ap)
    if d1 <= 0 and d2 <= 0:
        return math.sqrt(_dot(ap, ap))
    bp = _sub(p, b)
    d3, d4 = _dot(ab, bp), _dot(ac, bp)
    if d3 >= 0 and d4 <= d3:
        return math.sqrt(_dot(bp, bp))
    cp = _sub(p, c)
    d5, d6 = _dot(ab, cp), _dot(ac, cp)
    if d6 >= 0 and d5 <= d6:
        return math.sqrt(_dot(cp, cp))
    vc, vb, va = d1 * d4 - d3 * d2, d5 * d2 - d1 * d6, d3 * d6 - d5 * d4
    if vc <= 0 and d1 >= 0 and d3 <= 0:
        e = _less(ap, d1 / (d1 - d3), ab)
    elif vb <= 0 and d2 >= 0 and d6 <= 0:
        e = _less(ap, d2 / (d2 - d6), ac)
    elif va <= 0 and d4 - d3 >= 0 and d5 - d6 >= 0:
        e = _less(bp, (d4 - d3) / ((d4 - d3) + (d5 - d6)), _sub(c, b))
    else:
        total = va + vb + vc
        e = _less(_less(ap, vb / total, ab), vc / total, ac) if total > 0 else ap
    return math.sqrt(_dot(e, e))


@njit(cache=True)
def _surface_distance(points: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Distance [m] from each of `points` (N, 3) to the nearest of `triangles` (T, 3, 3): (N,)."""
    out = np.empty(len(points))
    for n in range(len(points)):
        p = (points[n, 0], points[n, 1], points[n, 2])
        best = np.inf
        for t in range(len(triangles)):
            tri = triangles[t]
            best = min(best, _triangle_distance(p, (tri[0, 0], tri[0, 1], tri[0, 2]), (tri[1, 0], tri[1, 1], tri[1, 2]),
                                                (tri[2, 0], tri[2, 1], tri[2, 2])))
        out[n] = best
    return out


@njit(cache=True)
def _winding_number(points: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Generalised winding number of `triangles` (T, 3, 3) about each of `points` (N, 3): (N,), about 1
    inside a closed, outward-oriented mesh, 0 outside (van Oosterom and Strackee's solid angles)."""
    out = np.empty(len(points))
    for n in range(len(points)):
        px, py, pz = points[n, 0], points[n, 1], points[n, 2]
        total = 0.0
        for t in range(len(triangles)):
            ax, ay, az = triangles[t, 0, 0] - px, triangles[t, 0, 1] - py, triangles[t, 0, 2] - pz
            bx, by, bz = triangles[t, 1, 0] - px, triangles[t, 1, 1] - py, triangles[t, 1, 2] - pz
            cx, cy, cz = triangles[t, 2, 0] - px, triangles[t, 2, 1] - py, triangles[t, 2, 2] - pz
            la = math.sqrt(ax * ax + ay * ay + az * az)
            lb = math.sqrt(bx * bx + by * by + bz * bz)
            lc = math.sqrt(cx * cx + cy * cy + cz * cz)
            det = ax * (by * cz - bz * cy) - ay * (bx * cz - bz * cx) + az * (bx * cy - by * cx)
            den = (la * lb * lc + (ax * bx + ay * by + az * bz) * lc + (ax * cx + ay * cy + az * cz) * lb
                   + (bx * cx + by * cy + bz * cz) * la)
            total += math.atan2(det, den)
        out[n] = total / (2 * math.pi)
    return out


@njit(cache=True)
def _holds(pieces: np.ndarray, centroids: np.ndarray, reach: float, centres: np.ndarray,
           radii: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Which pieces (S, 3, 3) each sphere (`centres` (C, 3), `radii` (C,)) holds whole, as (start
    (C + 1,), pieces) in compressed rows: sphere k holds pieces[start[k]:start[k + 1]]."""
    start = np.zeros(len(centres) + 1, np.int64)
    out = np.empty(1024, np.int64)
    for k in range(len(centres)):
        cx, cy, cz, r2 = centres[k, 0], centres[k, 1], centres[k, 2], radii[k] ** 2
        near2 = (radii[k] + reach) ** 2
        n = start[k]
        for s in range(len(pieces)):
            dx, dy, dz = centroids[s, 0] - cx, centroids[s, 1] - cy, centroids[s, 2] - cz
            if dx * dx + dy * dy + dz * dz > near2:
                continue
            inside = True
            for j in range(3):
                dx, dy, dz = pieces[s, j, 0] - cx, pieces[s, j, 1] - cy, pieces[s, j, 2] - cz
                if dx * dx + dy * dy + dz * dz > r2:
                    inside = False
                    break
            if inside:
                if n == len(out):
                    grown = np.empty(2 * len(out), np.int64)
                    grown[:n] = out[:n]
                    out = grown
                out[n] = s
                n += 1
        start[k + 1] = n
    return start, out[:start[-1]]


def _interior_candidates(triangles: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Grid points inside the mesh of `triangles` (T, 3, 3): centres (C, 3) and their depths below its
    surface (C,) [m]."""
    lo, hi = triangles.reshape(-1, 3).min(axis=0), triangles.reshape(-1, 3).max(axis=0)
    step = max(float((hi - lo).max()) / GRID_CELLS, 1e-6)
    axes = [lo[k] + step * (0.5 + np.arange(max(1, int(np.ceil((hi[k] - lo[k]) / step))))) for k in range(3)]
    grid = np.stack(np.meshgrid(*axes, indexing="ij"), axis=-1).reshape(-1, 3)
    inside = grid[np.abs(_winding_number(grid, triangles)) > 0.5]
    depth = _surface_distance(inside, triangles)
    keep = depth > 0
    return inside[keep], depth[keep]


def _interior_cover(pieces: np.ndarray, centres: np.ndarray, radii: np.ndarray,
                    max_spheres: int) -> tuple[list[int], list[np.ndarray]]:
    """Greedy set cover of `pieces` (S, 3, 3) by the candidate spheres (`centres` (C, 3), `radii` (C,)):
    the chosen candidates and the pieces each one holds (every piece at most once)."""
    centroids = pieces.mean(axis=1)
    reach = float(np.linalg.norm(pieces - centroids[:, None], axis=2).max())
    start, flat = _holds(pieces, centroids, reach, centres, radii)
    holds = [flat[start[k]:start[k + 1]] for k in range(len(centres))]
    free = np.ones(len(pieces), bool)
    heap = [(-len(h), k) for k, h in enumerate(holds) if len(h)]
    heapq.heapify(heap)
    chosen, owned = [], []
    while heap and len(chosen) < max_spheres:
        _, k = heapq.heappop(heap)
        mine = holds[k][free[holds[k]]]
        if not len(mine):
            continue
        if heap and len(mine) < -heap[0][0]:  # lazy greedy: its gain fell, look again later
            heapq.heappush(heap, (-len(mine), k))
            continue
        chosen.append(k)
        owned.append(mine)
        free[mine] = False
    return chosen, owned


def _group_spheres(pieces: np.ndarray, max_radius_m: float, max_spheres: int) -> tuple[np.ndarray, np.ndarray]:
    """Spheres around groups of `pieces` (S, 3, 3): the largest group split at its median along its
    longest side until every sphere is at most `max_radius_m` or there are `max_spheres`."""
    centroids = pieces.mean(axis=1)

    def group(indices: np.ndarray):
        centre, radius = _bounding(pieces[indices].reshape(-1, 3))
        return (-radius, int(indices[0]), indices, centre, radius)

    heap = [group(np.arange(len(pieces)))]
    while len(heap) < max_spheres and -heap[0][0] > max_radius_m and len(heap[0][2]) > 1:
        _, _, indices, _, _ = heapq.heappop(heap)
        c = centroids[indices]
        axis = int(np.argmax(c.max(axis=0) - c.min(axis=0)))
        order = indices[np.argsort(c[:, axis], kind="stable")]
        half = len(order) // 2
        heapq.heappush(heap, group(order[:half]))
        heapq.heappush(heap, group(order[half:]))
    return np.array([g[3] for g in heap]).reshape(-1, 3), np.array([g[4] for g in heap])


def piece_edge(corners: np.ndarray) -> float:
    """The longest piece edge [m] for triangles (T, 3, 3): `SUBDIVISION_EDGE_M`, or longer where that
    would cut them into more than `MAX_FIT_PIECES` pieces (a huge link: its spheres then bulge more,
    still covering it); a mesh of more triangles than that is not cut at all (one piece each)."""
    longest = np.max(np.linalg.norm(corners - np.roll(corners, 1, axis=1), axis=2), axis=1)
    edge = SUBDIVISION_EDGE_M
    while edge < longest.max():
        if float((np.maximum(1, np.ceil(longest / edge - 1e-12)) ** 2).sum()) <= MAX_FIT_PIECES:
            return edge
        edge *= 1.25
    return max(edge, float(longest.max()))


def _fit(mesh: Mesh, excess_m: float, max_spheres: int) -> tuple[np.ndarray, np.ndarray]:
    triangles = mesh.vertices[mesh.triangles]
    edge = piece_edge(triangles)
    if edge > SUBDIVISION_EDGE_M:
        log.info("mesh %s: cut into pieces of %.3g m (not %.3g m) to stay within %d pieces", mesh.source, edge,
                 SUBDIVISION_EDGE_M, MAX_FIT_PIECES)
    pieces = subdivide(triangles, edge)
    candidates, depth = _interior_candidates(triangles)
    tries = 6
    for step in range(tries):  # fewer, larger spheres until `max_spheres` suffice
        excess = excess_m * 1.5 ** step
        chosen, owned = _interior_cover(pieces, candidates, depth + excess, max_spheres)
        left = np.ones(len(pieces), bool)
        centres, radii = [], []
        for k, mine in zip(chosen, owned):
            left[mine] = False
            centres.append(candidates[k])
            radii.append(_holding(math.sqrt(float(((pieces[mine] - candidates[k]) ** 2).sum(axis=2).max()))))
        budget = max_spheres - len(centres)
        if not left.any():
            return np.array(centres).reshape(-1, 3), np.array(radii)
        if budget >= 1:
            largest = max(2 * excess, edge)
            rest_c, rest_r = _group_spheres(pieces[left], largest, budget)
            if rest_r.max() <= largest or step == tries - 1:
                return np.concatenate([np.array(centres).reshape(-1, 3), rest_c]), np.concatenate([radii, rest_r])
    # even at 7.6x the excess the interior cover needs every sphere and leaves pieces: spheres around groups
    return _group_spheres(pieces, 2 * excess_m, max_spheres)


def fit_spheres(mesh: Mesh, excess_m: float = SPHERE_EXCESS_M,
                max_spheres: int = MAX_SPHERES) -> tuple[np.ndarray, np.ndarray]:
    """Centres (K, 3) [m, mesh frame] and radii (K,) [m], K <= `max_spheres`, of spheres that cover
    every point of the surface of `mesh` (each piece of its subdivided triangles inside one sphere),
    bulging out of it by about `excess_m` [m] (more where `max_spheres` would not suffice).

    Fits are kept on disk, keyed to the mesh (its hash), the settings, the fit's version and the
    package's; a stored fit is used only when its recorded key and checksum match and its spheres
    hold every vertex of the mesh; any other file is fitted again and replaced, with a warning (a
    stale, shared or edited cache would otherwise change collision verdicts)."""
    key = (hashlib.sha1(mesh.vertices.tobytes() + mesh.triangles.tobytes()).hexdigest(), float(excess_m),
           int(max_spheres))
    if key in _CACHE:
        return _CACHE[key]
    stored = _disk_path(key)
    if stored is not None and stored.is_file():
        found = _read_fit(stored, key, mesh)
        if found is not None:
            _CACHE[key] = found
            return found
    progress.info("fitting spheres to a mesh of %d triangles for the fast backend (its first use: seconds to a "
                  "minute or more; kept on disk afterwards)", len(mesh.triangles))
    centres, radii = _fit(mesh, float(excess_m), int(max_spheres))
    _CACHE[key] = (centres, radii)
    if stored is not None:
        try:
            stored.parent.mkdir(parents=True, exist_ok=True)
            temporary = stored.with_suffix(f".{os.getpid()}.{threading.get_ident()}.tmp.npz")
            np.savez(temporary, centres=centres, radii=radii, key=np.array(_key_text(key)),
                     checksum=np.array(_checksum(centres, radii)))
            temporary.replace(stored)
        except OSError:
            pass  # no writable cache: fit again next time
    return centres, radii


def _key_text(key: tuple[str, float, int]) -> str:
    return f"{key[0]}|{key[1]!r}|{key[2]}|fit {FIT_VERSION}|harvestbench {_package_version()}"


def _checksum(centres: np.ndarray, radii: np.ndarray) -> str:
    return hashlib.sha256(np.ascontiguousarray(centres, dtype="<f8").tobytes()
                          + np.ascontiguousarray(radii, dtype="<f8").tobytes()).hexdigest()


def _package_version() -> str:
    from .. import __version__

    return __version__


def _read_fit(path: Path, key: tuple[str, float, int], mesh: Mesh) -> tuple[np.ndarray, np.ndarray] | None:
    """The fit stored at `path` if it is this mesh's and settings' and its spheres cover the mesh, else
    None (and a warning that says why; the caller fits again and replaces the file)."""
    try:
        with np.load(path, allow_pickle=False) as data:
            centres, radii = np.array(data["centres"]), np.array(data["radii"])
            stored_key, checksum = str(data["key"]), str(data["checksum"])
    except Exception as exc:  # a torn or foreign file (zipfile.BadZipFile, EOFError, KeyError, ...)
        why = f"unreadable ({type(exc).__name__})"
    else:
        if stored_key != _key_text(key):
            why = "written for another mesh, setting or version"
        elif (centres.dtype != np.float64 or radii.dtype != np.float64 or centres.ndim != 2 or centres.shape[1:] != (3,)
              or radii.shape != (len(centres),) or not 1 <= len(radii) <= key[2]):
            why = f"arrays of the wrong shape ({centres.shape}, {radii.shape})"
        elif not (np.all(np.isfinite(centres)) and np.all(np.isfinite(radii)) and np.all(radii > 0)):
            why = "non-finite or non-positive values"
        elif checksum != _checksum(centres, radii):
            why = "its checksum does not match its spheres (edited or corrupted)"
        elif not _hold_vertices(mesh.vertices, centres, radii):
            why = "its spheres do not hold every vertex of the mesh"
        else:
            return centres, radii
    log.warning("sphere-fit cache %s is %s: fitting the mesh again and replacing it", path, why)
    return None


def _hold_vertices(vertices: np.ndarray, centres: np.ndarray, radii: np.ndarray) -> bool:
    """Whether every vertex (V, 3) lies inside some sphere (a cheap necessary condition of a fit's
    cover: spheres shrunk or moved fail it)."""
    for start in range(0, len(vertices), 2048):
        v = vertices[start:start + 2048]
        d2 = ((v[:, None, :] - centres[None, :, :]) ** 2).sum(axis=2)  # (V, K)
        if not np.all((d2 <= (radii * (1 + 1e-12)) ** 2).any(axis=1)):
            return False
    return True


def _disk_path(key: tuple[str, float, int]) -> Path | None:
    root = os.environ.get("HARVESTBENCH_CACHE") or os.path.join(
        os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache"), "harvestbench")
    return (Path(root) / "spheres" / f"{key[0]}-{key[1]:g}-{key[2]}-v{FIT_VERSION}-{_package_version()}.npz"
            if root else None)


def coverage_margin(mesh: Mesh, centres: np.ndarray, radii: np.ndarray) -> float:
    """The least, over the pieces of the mesh's subdivided triangles, of how far inside some single
    sphere all three corners of the piece lie [m]; >= 0: every piece, hence every point of the
    surface (and every vertex), is inside the spheres."""
    corners = mesh.vertices[mesh.triangles]
    pieces = subdivide(corners, piece_edge(corners))
    worst = np.inf
    for start in range(0, len(pieces), 4096):
        p = pieces[start:start + 4096]
        d = np.sqrt(((p[:, :, None, :] - centres[None, None, :, :]) ** 2).sum(axis=-1))  # (S, 3, K)
        worst = min(worst, float((radii[None, :] - d.max(axis=1)).max(axis=1).min()))
    return worst
