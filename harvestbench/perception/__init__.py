"""What the robot sees: point clouds as obstacles (`PointCloud`, PLY and PCD files) and a simulated depth
camera (`DepthCamera`, seeded `DepthNoise`) that ray-casts a true scene into a depth image and a cloud.

A cloud enters a scene as the boxes of its occupied voxels (`PointCloud.obstacles`, each grown by the
points' radius, runs along x merged into one box): every backend checks them as it checks boxes, so
python-fcl and the fast kernels agree on a cloud as on any scene, and no point's sphere is missed.
An OctoMap occupancy tree (MoveIt's sensed occupancy) enters a scene the same way (`octomap_obstacles`).
"""

from ._camera import DepthCamera, DepthImage, DepthNoise
from ._cloud import PointCloud, read_cloud, read_pcd, read_ply, write_pcd, write_ply
from ._octomap import binary_octree, occupied_leaves, octomap_obstacles
from ._perceived import KNOWN_KINDS, OUTCOMES, perceive, perceived_scenario, seen_cloud, truth_columns

__all__ = ["binary_octree", "DepthCamera", "DepthImage", "DepthNoise", "KNOWN_KINDS", "occupied_leaves",
           "octomap_obstacles", "OUTCOMES", "perceive", "perceived_scenario", "PointCloud", "read_cloud", "read_pcd",
           "read_ply", "seen_cloud", "truth_columns", "write_pcd", "write_ply"]
