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
robot_model_name: panda
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
world:
  collision_objects:
    - primitive_poses:
        - position: [0.7543329413032547, 0.06484872524821828, 0.2709367320479329]
          orientation: [0, 0, -0.01086296865849752, 0.9999409962152389]
      id: Cube1
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
    - id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [0.7543329413032547, 0.06484872524821828, 0.1909367320479329]
          orientation: [0, 0, -0.01086296865849752, 0.9999409962152389]
    - primitive_poses:
        - orientation: [0, 0, -0.01086296865849752, 0.9999409962152389]
          position: [1.104250338441602, 0.05724509585665523, 0.550936732047933]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      id: side_back
    - id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.01086296865849752, 0.9999409962152389]
          position: [0.8043211408944471, 0.06376249247799498, 0.9009367320479329]
    - id: side_frontA
      primitive_poses:
        - position: [0.4044155441649074, 0.07245235463978132, 0.3509367320479329]
          orientation: [0, 0, -0.01086296865849752, 0.9999409962152389]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - id: side_frontB
      primitive_poses:
        - position: [0.4044155441649074, 0.07245235463978132, 0.6509367320479329]
          orientation: [0, 0, -0.01086296865849752, 0.9999409962152389]
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
    - primitive_poses:
        - position: [0.7467293119116917, -0.2850686718901289, 0.550936732047933]
          orientation: [0, 0, -0.01086296865849752, 0.9999409962152389]
      id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
    - primitive_poses:
        - orientation: [0, 0, -0.01086296865849752, 0.9999409962152389]
          position: [0.7619365706948177, 0.4147661223865654, 0.550936732047933]
      id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box