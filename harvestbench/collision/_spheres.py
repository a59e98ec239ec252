"""Conservative sphere models of triangle meshes, for the fast backend (what VAMP and cuRobo fit by hand).

`fit_spheres` cuts a mesh's triangles into small ones (no edge longer than `SUBDIVISION_EDGE_M`),
splits the small triangles into groups and puts one sphere around each group's vertices: every
small triangle lies inside the sphere of its group (a sphere is convex), so the spheres cover every
point of the mesh's surface, the part python-fcl tests. `max_radius_m` trades sphere count against
excess volume: the largest sphere is split first, until every sphere is at most that large or
`max_spheres` are used. Fits are cached per mesh in the process.
"""

from __future__ import annotations

import hashlib
import heapq
import math

import numpy as np

from .._geometry import Mesh

#: default largest sphere [m] and most spheres per mesh
SPHERE_RADIUS_M = 0.04
MAX_SPHERES = 32
#: triangles are cut to edges of at most this [m] before grouping (small pieces give tight spheres)
SUBDIVISION_EDGE_M = 0.01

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


def _bounding(points: np.ndarray) -> tuple[np.ndarray, float]:
    """Centre (3,) of the box around `points` (N, 3) and the radius [m] that holds them all."""
    centre = 0.5 * (points.min(axis=0) + points.max(axis=0))
    radius = math.sqrt(float(np.max(np.sum((points - centre) ** 2, axis=1))))
    return centre, radius * (1.0 + 1e-9) + 1e-12


def fit_spheres(mesh: Mesh, max_radius_m: float = SPHERE_RADIUS_M,
                max_spheres: int = MAX_SPHERES) -> tuple[np.ndarray, np.ndarray]:
    """Centres (K, 3) [m, mesh frame] and radii (K,) [m] of spheres that cover every point of the
    surface of `mesh` (each piece of its subdivided triangles inside one sphere)."""
    key = (hashlib.sha1(mesh.vertices.tobytes() + mesh.triangles.tobytes()).hexdigest(), float(max_radius_m),
           int(max_spheres))
    if key in _CACHE:
        return _CACHE[key]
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
    return centres, radii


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
