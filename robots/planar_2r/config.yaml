# Planar two-link arm of the paper's first example (top view: both joints turn about the vertical
# axis). Units: metres, radians, seconds. All values are assumptions: the paper gives no dimensions.
name: planar_2r
description: Two revolute joints about z; link lengths 0.50 m and 0.40 m.
urdf: planar_2r.urdf
tcp_frame: tool
home: [0.0, 0.0]
acceleration:
  theta1: 3.0
  theta2: 3.0
allowed_collisions: []
assumptions:
  links: "link lengths 0.50 m and 0.40 m, cross-sections 50 and 40 mm"
  limits: "theta1 +-180 deg, theta2 +-170 deg, 90 deg/s, 3 rad/s^2"
