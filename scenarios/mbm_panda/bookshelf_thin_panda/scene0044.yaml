fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_model_name: panda
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.2532540058066006, 0.9673998183496368]
          position: [0.9192851155390248, -0.2373405027565709, -0.26]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.2532540058066006, 0.9673998183496368]
          position: [0.6584163410096147, -0.0891877606329341, 0.74]
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.2532540058066006, 0.9673998183496368]
          position: [0.6570232697898853, -0.09166609791100327, -0.26]
    - primitive_poses:
        - position: [0.65231687667267, -0.7122891838236762, -0.01000000000000001]
          orientation: [0, 0, -0.2532540058066006, 0.9673998183496368]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, -0.2532540058066006, 0.9673998183496368]
          position: [0.2965935542178793, -0.7328870115119366, -0.01000000000000001]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.2532540058066006, 0.9673998183496368]
          position: [0.9344808583988888, -0.2103065826926181, 0.24]
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.2532540058066006, 0.9673998183496368]
          position: [0.6211817660521516, -0.1554297688255052, 0.24]
    - id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.2532540058066006, 0.9673998183496368]
          position: [0.6048367349571804, -0.7967585228746785, 0.49]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4530447851577079, -0.4545531314154556, 0.49]
          orientation: [0, 0, -0.2532540058066006, 0.9673998183496368]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can9
      primitive_poses:
        - orientation: [0, 0, -0.2532540058066006, 0.9673998183496368]
          position: [0.9276458927672557, -0.2224662984912762, 0.74]
    - id: leg_bl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.2532540058066006, 0.9673998183496368]
          position: [0.7035099727287962, -1.029381128054222, 0.12]
    - primitive_poses:
        - position: [1.193505731156043, -0.1576563109684012, 0.12]
          orientation: [0, 0, -0.2532540058066006, 0.9673998183496368]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_br
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_fl
      primitive_poses:
        - orientation: [0, 0, -0.2532540058066006, 0.9673998183496368]
          position: [0.180475082477304, -0.7353836729978739, 0.12]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, -0.2532540058066006, 0.9673998183496368]
          position: [0.6704708409045507, 0.1363411440879467, 0.12]
    - primitive_poses:
        - orientation: [0, 0, -0.2532540058066006, 0.9673998183496368]
          position: [0.6869904068166736, -0.4465199919831376, -0.35]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.2532540058066006, 0.9673998183496368]
          position: [0.6869904068166736, -0.4465199919831376, 0.15]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.2532540058066006, 0.9673998183496368]
          position: [0.6869904068166736, -0.4465199919831376, -0.09999999999999998]
    - primitive_poses:
        - orientation: [0, 0, -0.2532540058066006, 0.9673998183496368]
          position: [0.6869904068166736, -0.4465199919831376, 0.4000000000000001]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.2532540058066006, 0.9673998183496368]
          position: [0.6869904068166736, -0.4465199919831376, 0.6500000000000001]
      id: shelf_top
    - id: shelf_top_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.6869904068166736, -0.4465199919831376, 0.9000000000000001]
          orientation: [0, 0, -0.2532540058066006, 0.9673998183496368]
    - primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.6869904068166736, -0.4465199919831376, 0.2000000000000001]
          orientation: [0, 0, -0.2532540058066006, 0.9673998183496368]
      id: shelf_vert
robot_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
allowed_collision_matrix:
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
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]