# Franka Emika Panda from the example-robot-data package (its sphere-and-cylinder collision model),
# to show that nothing in harvestbench is tied to one robot. Units: metres, radians, seconds.
name: panda
description: Franka Emika Panda, 7 revolute joints, fingers locked half open.
# Resolved inside the installed example-robot-data package (share/example-robot-data/robots/).
urdf: package://example-robot-data/robots/panda_description/urdf/panda_collision.urdf
srdf: package://example-robot-data/robots/panda_description/srdf/panda.srdf
tcp_frame: panda_hand_tcp
locked_joints:
  panda_finger_joint1: 0.02
  panda_finger_joint2: 0.02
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
  fingers: "fingers locked at 0.02 m each (not planned)"
