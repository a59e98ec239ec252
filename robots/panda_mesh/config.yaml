# Franka Emika Panda from example-robot-data with its collision meshes (panda.urdf, STL per link):
# python-fcl tests the meshes' triangles, the fast backend spheres fitted to them
# (harvestbench/collision/_spheres.py). Fingers locked open, as in MotionBenchMaker's problems.
name: panda_mesh
description: Franka Emika Panda, 7 revolute joints, collision meshes, fingers locked open (0.04 m each).
urdf: package://example-robot-data/robots/panda_description/urdf/panda.urdf
srdf: package://example-robot-data/robots/panda_description/srdf/panda.srdf
tcp_frame: panda_hand_tcp
locked_joints:
  panda_finger_joint1: 0.04
  panda_finger_joint2: 0.04
home: [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
# Franka's published joint acceleration limits [rad/s^2].
acceleration:
  panda_joint1: 15.0
  panda_joint2: 7.5
  panda_joint3: 10.0
  panda_joint4: 12.5
  panda_joint5: 15.0
  panda_joint6: 20.0
  panda_joint7: 20.0
allowed_collisions: []
assumptions:
  fingers: "fingers locked open at 0.04 m each (not planned), as MotionBenchMaker's problems have them"
  spheres: "fast backend: spheres of at most 4 cm fitted to each collision mesh (at most 32 per link)"
