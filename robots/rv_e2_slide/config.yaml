# What the URDF cannot hold. Units: metres, radians, seconds.
# Sources: ../shared domain notes restating the Mitsubishi RV-2F description (the closest documented
# stand-in for the RV-E2 of Van Henten et al. 2003). Every value that is not from there is listed
# under `assumptions`.
name: rv_e2_slide
description: >
  The paper's 7-DOF harvest manipulator: a horizontal linear slide along the rail (x) carrying a
  6R anthropomorphic arm with a spherical wrist and a gripper/cutter end-effector.
urdf: rv_e2_slide.urdf
tcp_frame: tcp
# slide [m], j1..j6 [rad]: transport posture in the path: arm upright over the vehicle, forearm
# pointing back along the vehicle, tool down.
home: [0.0, 3.1416, 0.0, 1.5708, 0.0, 1.5708, 0.0]
# Joint acceleration limits [m/s^2 for the slide, rad/s^2 for revolute joints].
acceleration:
  slide: 1.0
  j1: 10.47   # 600 deg/s^2
  j2: 5.24    # 300 deg/s^2
  j3: 10.47   # 600 deg/s^2
  j4: 15.71   # 900 deg/s^2
  j5: 15.71   # 900 deg/s^2
  j6: 25.13   # 1440 deg/s^2
# Link pairs never checked against each other (adjacent links are skipped automatically).
allowed_collisions: []

assumptions:
  slide: "1.0 m stroke (-0.5..0.5 m about the vehicle centre), horizontal along the rail, 0.5 m/s; carriage 0.15 m toward the crop side"
  base_height: "arm base 0.85 m above the rail (slide 0.80 m + carriage 0.05 m)"
  acceleration: "not published: each joint reaches full speed in 0.5 s (twice the speed limit per second); slide 1.0 m/s^2"
  payload: "about 2 kg (RV-E2 model series)"
  end_effector: "box 60 x 60 x 150 mm past the flange; tool-centre point 120 mm past the flange"
  link_boxes: "box sizes around the RV-2F link lengths are estimates (no CAD model published)"
  elbow_offset: "50 mm elbow offset modelled as a shift of the forearm axis behind the elbow axis at the upright posture"
