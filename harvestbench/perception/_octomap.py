"""OctoMap occupancy trees (`octomap_msgs/Octomap`, as a MoveIt planning scene carries sensed
occupancy) read into obstacles: the occupied leaves of the tree, the finest as a point cloud's boxes
(`PointCloud`, runs of voxels along x merged), the coarser ones (pruned: 8^k voxels at once) as one box
each.

The message's `data` is OctoMap's own serialisation of an `OcTree` of depth 16, depth first from
the root: `binary: true` (two bytes a node, two bits a child, lowest first: child i's bit 2i alone a
free leaf, bit 2i + 1 alone an occupied leaf, both an inner node, neither absent; then the inner
children in order) or `binary: false` with `id: OcTree` (a node: its log-odds as float32 and a byte
of which children exist; a leaf is occupied at log-odds 0 and above, OctoMap's default threshold of
0.5). Child i lies on the upper side along x where bit 0 of i is set, along y bit 1, along z bit 2.
Key k (0 .. 2^16) is the coordinate (k - 2^15) x the resolution in the tree's frame.
"""

from __future__ import annotations

import struct

import numpy as np

from .._errors import InputError
from .._geometry import Box
from .._limits import MAX_OBSTACLES
from .._scene import Obstacle
from ._cloud import MAX_CLOUD_POINTS, PointCloud

#: OctoMap's tree depth and the key of the tree's centre
TREE_DEPTH = 16
TREE_CENTRE_KEY = 1 << (TREE_DEPTH - 1)


def occupied_leaves(data: bytes, binary: bool) -> tuple[np.ndarray, np.ndarray]:
    """(lower keys (K, 3) int64, edge in keys (K,) int64) of the occupied leaves of a serialised OcTree
    (`binary` or full, see the module's docstring), depth first; an InputError where the data end early
    or go on after the tree."""
    data = bytes(data)
    if not data:
        return np.zeros((0, 3), dtype=np.int64), np.zeros(0, dtype=np.int64)
    lows, edges = [], []
    stack = [(0, 0, 0, 0)]  # (depth, lower key x, y, z) of the nodes still to read, the next on top
    at = 0
    while stack:
        depth, x, y, z = stack.pop()
        half = (1 << (TREE_DEPTH - depth)) // 2  # a child's edge in keys (0 at the finest voxels)
        inner = []
        if binary:
            if at + 2 > len(data):
                raise InputError(f"octomap data: ends inside a node at byte {at} of {len(data)}")
            bits = data[at] | (data[at + 1] << 8)
            at += 2
            for i in range(8):
                state = (bits >> (2 * i)) & 3
                if state == 0 or state == 1:  # absent, free leaf
                    continue
                child = (depth + 1, x + half * (i & 1), y + half * ((i >> 1) & 1), z + half * ((i >> 2) & 1))
                if state == 2:
                    lows.append(child[1:])
                    edges.append(half)
                elif depth + 1 == TREE_DEPTH:
                    raise InputError(f"octomap data: an inner node below the tree's depth of {TREE_DEPTH} (byte {at})")
                else:
                    inner.append(child)
        else:
            if at + 5 > len(data):
                raise InputError(f"octomap data: ends inside a node at byte {at} of {len(data)}")
            (value,) = struct.unpack_from("<f", data, at)
            children = data[at + 4]
            at += 5
            if not children:  # a leaf: occupied at log-odds 0 and above (OctoMap's isNodeOccupied)
                if value >= 0.0:
                    lows.append((x, y, z))
                    edges.append(1 << (TREE_DEPTH - depth))
                continue
            if depth == TREE_DEPTH:
                raise InputError(f"octomap data: a node below the tree's depth of {TREE_DEPTH} (byte {at})")
            for i in range(8):
                if (children >> i) & 1:
                    inner.append((depth + 1, x + half * (i & 1), y + half * ((i >> 1) & 1), z + half * ((i >> 2) & 1)))
        stack.extend(reversed(inner))  # the first child read next
    if at != len(data):
        raise InputError(f"octomap data: {len(data) - at} bytes after the tree's last node")
    return np.array(lows, dtype=np.int64).reshape(-1, 3), np.array(edges, dtype=np.int64)


def binary_octree(keys: np.ndarray) -> bytes:
    """The binary serialisation (as `occupied_leaves` reads it) of an OcTree whose occupied leaves are
    the finest voxels of `keys` (K, 3) (integers in [0, 2^16)), unpruned: for writing occupancy that
    MoveIt reads, and for tests."""
    given = np.asarray(keys, dtype=float).reshape(-1, 3)
    if len(given) and (not np.all(given == np.round(given)) or given.min() < 0 or given.max() >= 1 << TREE_DEPTH):
        raise InputError(f"binary_octree: keys must be integers in [0, {1 << TREE_DEPTH})")
    keys = np.unique(given.astype(np.int64), axis=0)
    out = bytearray()

    def node(depth: int, members: np.ndarray) -> None:
        shift = TREE_DEPTH - depth - 1
        child = ((members[:, 0] >> shift) & 1) | (((members[:, 1] >> shift) & 1) << 1) | (((members[:, 2] >> shift) & 1) << 2)
        bits, inner = 0, []
        for i in range(8):
            mine = members[child == i]
            if not len(mine):
                continue
            if depth + 1 == TREE_DEPTH:
                bits |= 2 << (2 * i)  # an occupied leaf
            else:
                bits |= 3 << (2 * i)
                inner.append(mine)
        out.extend((bits & 0xFF, bits >> 8))
        for mine in inner:
            node(depth + 1, mine)

    if len(keys):
        node(0, keys)
    return bytes(out)


def octomap_obstacles(data: bytes, binary: bool, resolution_m: float, pose: np.ndarray, name: str = "octomap",
                      kind: str = "other") -> list[Obstacle]:
    """The occupied leaves of a serialised OcTree (`occupied_leaves`) of `resolution_m` [m] in the frame
    `pose` (4, 4) as obstacles: the finest voxels as the boxes of a `PointCloud` of their centres (radius
    half the resolution: each run's box is exactly its voxels), named NAME/0, NAME/1, ...; each coarser
    leaf one box, named NAME/block_K."""
    lows, edges = occupied_leaves(data, binary)
    finest = edges == 1
    if finest.sum() > MAX_CLOUD_POINTS:
        raise InputError(f"octomap: {int(finest.sum()):,} occupied voxels, more than the {MAX_CLOUD_POINTS:,} read")
    centres = (lows[finest] - TREE_CENTRE_KEY + 0.5) * resolution_m
    out = PointCloud(centres, resolution_m / 2, resolution_m, pose).obstacles(name, kind) if len(centres) else []
    blocks = np.flatnonzero(~finest)
    if len(out) + len(blocks) > MAX_OBSTACLES:
        raise InputError(f"octomap: {len(out) + len(blocks):,} boxes, more than a scene's {MAX_OBSTACLES:,} obstacles")
    for k, leaf in enumerate(blocks):
        edge = edges[leaf] * resolution_m
        T = np.array(pose, dtype=float)
        T[:3, 3] = T[:3, :3] @ ((lows[leaf] - TREE_CENTRE_KEY) * resolution_m + edge / 2) + T[:3, 3]
        out.append(Obstacle(f"{name}/block_{k}", kind, Box((edge, edge, edge)), T))
    return out
