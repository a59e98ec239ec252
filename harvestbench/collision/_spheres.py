"""Conservative sphere models of triangle meshes, for the fast backend (what VAMP and cuRobo fit by hand).

`fit_spheres` cuts a mesh's triangles into small ones (no edge longer than `SUBDIVISION_EDGE_M`),
splits the small triangles into groups and puts one sphere around each group's vertices: every
small triangle lies inside the sphere of its group (a sphere is convex), so the spheres cover every
point of the mesh's surface, the part python-fcl tests. `max_radius_m` trades sphere count against
excess volume: the largest sphere is split first, until every sphere is at most that large or
`max_spheres` are used. Fits are cached per mesh in the process and on disk
(`$XDG_CACHE_HOME/harvestbench/spheres`, default `~/.cache`; `HARVESTBENCH_CACHE` overrides it).
"""

from __future__ import annotations

import hashlib
import heapq
import math
import os
import threading
from pathlib import Path

import numpy as np

from .._geometry import Mesh

#: default largest sphere [m] and most spheres per mesh (measured on the MotionBenchMaker-format test
#: problems: 3 cm / 160 keeps 97.5 % of the mesh-valid starts and goals valid at ~10 us a state;
#: 4 cm / 32: 92.5 % at ~3 us; 2.5 cm / 128: 96.7 %)
SPHERE_RADIUS_M = 0.03
MAX_SPHERES = 160
#: triangles are cut to edges of at most this [m] before grouping (small pieces give tight spheres)
SUBDIVISION_EDGE_M = 0.01
#: centring steps of each sphere toward its points' smallest enclosing ball
BALL_STEPS = 40

#: bump when the fitting changes (cached fits of older versions are not read)
FIT_VERSION = 2

_CACHE: dict[tuple[str, float, int], tuple[np.ndarray, np.ndarray]] = {}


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
    return best, best_radius * (1.0 + 1e-9) + 1e-12


def fit_spheres(mesh: Mesh, max_radius_m: float = SPHERE_RADIUS_M,
                max_spheres: int = MAX_SPHERES) -> tuple[np.ndarray, np.ndarray]:
    """Centres (K, 3) [m, mesh frame] and radii (K,) [m] of spheres that cover every point of the
    surface of `mesh` (each piece of its subdivided triangles inside one sphere)."""
    key = (hashlib.sha1(mesh.vertices.tobytes() + mesh.triangles.tobytes()).hexdigest(), float(max_radius_m),
           int(max_spheres))
    if key in _CACHE:
        return _CACHE[key]
    stored = _disk_path(key)
    if stored is not None and stored.is_file():
        try:
            with np.load(stored) as data:
                _CACHE[key] = (data["centres"], data["radii"])
            return _CACHE[key]
        except Exception:  # a torn or foreign file (zipfile.BadZipFile, EOFError, ...): fit again
            pass
    pieces = subdivide(mesh.vertices[mesh.triangles], SUBDIVISION_EDGE_M)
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
    centres = np.array([g[3] for g in heap])
    radii = np.array([g[4] for g in heap])
    _CACHE[key] = (centres, radii)
    if stored is not None:
        try:
            stored.parent.mkdir(parents=True, exist_ok=True)
            temporary = stored.with_suffix(f".{os.getpid()}.{threading.get_ident()}.tmp.npz")
            np.savez(temporary, centres=centres, radii=radii)
            temporary.replace(stored)
        except OSError:
            pass  # no writable cache: fit again next time
    return centres, radii


def _disk_path(key: tuple[str, float, int]) -> Path | None:
    root = os.environ.get("HARVESTBENCH_CACHE") or os.path.join(
        os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache"), "harvestbench")
    return Path(root) / "spheres" / f"{key[0]}-{key[1]:g}-{key[2]}-v{FIT_VERSION}.npz" if root else None


def coverage_margin(mesh: Mesh, centres: np.ndarray, radii: np.ndarray) -> float:
    """The least, over the pieces of the mesh's subdivided triangles, of how far inside some single
    sphere all three corners of the piece lie [m]; >= 0: every piece, hence every point of the
    surface (and every vertex), is inside the spheres."""
    pieces = subdivide(mesh.vertices[mesh.triangles], SUBDIVISION_EDGE_M)
    worst = np.inf
    for start in range(0, len(pieces), 4096):
        p = pieces[start:start + 4096]
        d = np.sqrt(((p[:, :, None, :] - centres[None, None, :, :]) ** 2).sum(axis=-1))  # (S, 3, K)
        worst = min(worst, float((radii[None, :] - d.max(axis=1)).max(axis=1).min()))
    return worst
