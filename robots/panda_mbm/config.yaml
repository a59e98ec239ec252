# MotionBenchMaker's Panda (robowflex_resources), the robot the field's standard Panda problems were made for,
# as VAMP ships it (Apache-2.0, LICENSE-vamp.txt; README.md says where it came from and what was changed).
# Reference backend (python-fcl): the collision meshes (panda.urdf, meshes/collision/). Fast backend: the
# field's sphere model of the same robot (panda_spherized.urdf, 59 spheres), two levels as VAMP: a bounding
# sphere per link, then its spheres. Units: metres, radians, seconds.
name: panda_mbm
description: MotionBenchMaker's Franka Panda, 7 revolute joints, fingers fixed at 0.065 m, meshes on python-fcl and the spherized model on the fast backend.
urdf: panda.urdf
srdf: panda.srdf
collision_spheres: panda_spherized.urdf
tcp_frame: panda_grasptarget
home: [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
# Franka's published joint acceleration limits [rad/s^2] (position and velocity limits: the URDF's, which are
# robowflex's: e.g. joint 4 -3.1416..0.0873 rad, wider than Franka's published -3.0718..-0.0698)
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
  fingers: "fingers fixed at 0.065 m from the hand's centre (fixed joints in the URDF, as the problems were made)"
  acceleration: "Franka's published acceleration limits (the URDF has none)"
  spheres: "fast backend: the spherized URDF's 59 spheres, the field's (VAMP's) stand-in for the meshes; not a bound on them (they miss about 5 % of the meshes' contacts on uniform states, mostly panda_link5 against link7 and the hand); check-moveit measures where they disagree"
