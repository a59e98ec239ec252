# Franka Emika Panda from example-robot-data with its collision meshes (panda.urdf, an STL per link):
# python-fcl tests the meshes' triangles, the fast backend spheres fitted to them
# (harvestbench/collision/_spheres.py) and, where one touches, the mesh's convex hull. Fingers locked open, as in MotionBenchMaker's problems.
# Units: metres, radians, seconds.
name: panda
description: Franka Emika Panda, 7 revolute joints, collision meshes (fitted spheres and convex hulls on the fast backend), fingers locked open (0.04 m each).
# Resolved inside the installed example-robot-data package (share/example-robot-data/robots/).
urdf: package://example-robot-data/robots/panda_description/urdf/panda.urdf
srdf: package://example-robot-data/robots/panda_description/srdf/panda.srdf
tcp_frame: panda_hand_tcp
locked_joints:
  panda_finger_joint1: 0.04
  panda_finger_joint2: 0.04
home: [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
# Franka's published joint acceleration limits [rad/s^2] (position and velocity limits: the URDF's,
# which are Franka's published ones: e.g. joint 4 -3.0718..-0.0698 rad, 2.175 / 2.61 rad/s).
acceleration:
  panda_joint1: 15.0
  panda_joint2: 7.5
  panda_joint3: 10.0
  panda_joint4: 12.5
  panda_joint5: 15.0
  panda_joint6: 20.0
  panda_joint7: 20.0
allowed_collisions: []
# the fast backend's spheres for the mesh links: at most 4 mm out of each mesh, at most 160 a mesh
sphere_fit: {excess_m: 0.004, max_per_mesh: 160}
assumptions:
  fingers: "fingers locked open at 0.04 m each (not planned), as MotionBenchMaker's problems have them; a scenario's locked_joints changes it"
  spheres: "fast backend: spheres fitted to each collision mesh, bulging at most about 4 mm out of it, at most 160 per mesh (conservative: every surface point inside a sphere); the convex hull of the mesh decides where a sphere touches"
