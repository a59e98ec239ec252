# Franka Emika Panda from the example-robot-data package with its sphere-and-cylinder collision
# model (panda_collision.urdf): fatter than the real links and fast on both backends; kept for
# comparison with the mesh model that `panda` uses. Units: metres, radians, seconds.
name: panda_spheres
description: Franka Emika Panda, 7 revolute joints, example-robot-data's sphere-and-cylinder collision model, fingers locked open (0.04 m each).
# Resolved inside the installed example-robot-data package (share/example-robot-data/robots/).
urdf: package://example-robot-data/robots/panda_description/urdf/panda_collision.urdf
srdf: package://example-robot-data/robots/panda_description/srdf/panda.srdf
tcp_frame: panda_hand_tcp
locked_joints:
  panda_finger_joint1: 0.04
  panda_finger_joint2: 0.04
home: [0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785]
# Franka's published joint acceleration limits [rad/s^2] (position and velocity limits: the URDF's,
# which are Franka's published ones).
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
  fingers: "fingers locked open at 0.04 m each (not planned), as MotionBenchMaker's problems have them; a scenario's locked_joints changes it"
