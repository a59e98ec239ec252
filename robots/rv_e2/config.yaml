# The RV-E2 stand-in of rv_e2_slide with the slide removed (6 DOF, fixed base), for the paper's
# second example. Units: metres, radians, seconds. Sources and assumptions as in rv_e2_slide.
name: rv_e2
description: The 6R anthropomorphic arm of the harvest robot on a fixed base.
urdf: rv_e2.urdf
tcp_frame: tcp
home: [0.0, 0.0, 1.5708, 0.0, 1.5708, 0.0]
acceleration:
  j1: 10.47
  j2: 5.24
  j3: 10.47
  j4: 15.71
  j5: 15.71
  j6: 25.13
allowed_collisions: []
assumptions:
  acceleration: "not published: each joint reaches full speed in 0.5 s"
  end_effector: "box 60 x 60 x 150 mm past the flange; tool-centre point 120 mm past the flange"
  link_boxes: "box sizes around the RV-2F link lengths are estimates (no CAD model published)"
