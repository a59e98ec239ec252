allowed_collision_matrix:
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]
  entry_values:
    - [false, true, false, false, false, true, true, false, true, true, true]
    - [true, false, false, false, false, true, true, false, true, true, true]
    - [false, false, false, true, true, true, true, false, false, false, false]
    - [false, false, true, false, true, true, true, false, false, false, false]
    - [false, false, true, true, false, true, true, false, true, false, false]
    - [true, true, true, true, true, false, true, true, true, true, true]
    - [true, true, true, true, true, true, false, true, true, true, true]
    - [false, false, false, false, false, true, true, false, true, false, false]
    - [true, true, false, false, true, true, true, true, false, true, true]
    - [true, true, false, false, false, true, true, false, true, false, true]
    - [true, true, false, false, false, true, true, false, true, true, false]
robot_model_name: panda
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.09221523094570916, 0.9957390979476649]
          position: [0.9169709729188684, -0.1435080030236126, -0.26]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6252552588299946, -0.07138184022524463, 0.74]
          orientation: [0, 0, -0.09221523094570916, 0.9957390979476649]
      id: Can10
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.09221523094570916, 0.9957390979476649]
          position: [0.6464192052900745, 0.04190220111683706, -0.26]
      id: Can2
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8464370698551783, -0.5210541098311092, -0.01000000000000001]
          orientation: [0, 0, -0.09221523094570916, 0.9957390979476649]
      id: Can3
    - primitive_poses:
        - position: [0.5750125413611248, -0.3403155239131073, -0.01000000000000001]
          orientation: [0, 0, -0.09221523094570916, 0.9957390979476649]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.9556244803123057, 0.06339223355722123, 0.24]
          orientation: [0, 0, -0.09221523094570916, 0.9957390979476649]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.6521619489356089, 0.07264132672296184, 0.24]
          orientation: [0, 0, -0.09221523094570916, 0.9957390979476649]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can7
      primitive_poses:
        - orientation: [0, 0, -0.09221523094570916, 0.9957390979476649]
          position: [0.8892361336912102, -0.2919639953692929, 0.49]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5672372706069149, -0.3819341367378571, 0.49]
          orientation: [0, 0, -0.09221523094570916, 0.9957390979476649]
    - primitive_poses:
        - orientation: [0, 0, -0.09221523094570916, 0.9957390979476649]
          position: [0.9479089316105677, 0.02209329435638713, 0.74]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, -0.09221523094570916, 0.9957390979476649]
          position: [1.007545749185371, -0.7477492535959853, 0.12]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.191190370943203, 0.2352434487672738, 0.12]
          orientation: [0, 0, -0.09221523094570916, 0.9957390979476649]
    - primitive_poses:
        - position: [0.4177501277674157, -0.6375624805412861, 0.12]
          orientation: [0, 0, -0.09221523094570916, 0.9957390979476649]
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - position: [0.6013947495252477, 0.345430221821973, 0.12]
          orientation: [0, 0, -0.09221523094570916, 0.9957390979476649]
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - position: [0.8044702493553095, -0.2011595158870062, -0.35]
          orientation: [0, 0, -0.09221523094570916, 0.9957390979476649]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.8044702493553095, -0.2011595158870062, 0.15]
          orientation: [0, 0, -0.09221523094570916, 0.9957390979476649]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.09221523094570916, 0.9957390979476649]
          position: [0.8044702493553095, -0.2011595158870062, -0.09999999999999998]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.09221523094570916, 0.9957390979476649]
          position: [0.8044702493553095, -0.2011595158870062, 0.4000000000000001]
    - primitive_poses:
        - orientation: [0, 0, -0.09221523094570916, 0.9957390979476649]
          position: [0.8044702493553095, -0.2011595158870062, 0.6500000000000001]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8044702493553095, -0.2011595158870062, 0.9000000000000001]
          orientation: [0, 0, -0.09221523094570916, 0.9957390979476649]
    - primitive_poses:
        - orientation: [0, 0, -0.09221523094570916, 0.9957390979476649]
          position: [0.8044702493553095, -0.2011595158870062, 0.2000000000000001]
      id: shelf_vert
      primitives:
        - dimensions: [0.62, 0.04, 1.4]
          type: box