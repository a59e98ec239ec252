name: ""
world:
  collision_objects:
    - primitive_poses:
        - position: [0.7608632815924598, -0.08392615827711547, 0.3763119928799721]
          orientation: [0, 0, -0.01316826341356711, 0.9999132946604276]
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      id: Cube1
    - id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [0.7608632815924598, -0.08392615827711547, 0.2963119928799721]
          orientation: [0, 0, -0.01316826341356711, 0.9999132946604276]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      primitive_poses:
        - position: [1.110741899379529, -0.09314314343548684, 0.6563119928799721]
          orientation: [0, 0, -0.01316826341356711, 0.9999132946604276]
      id: side_back
    - id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.01316826341356711, 0.9999132946604276]
          position: [0.8108459412763268, -0.08524287044259708, 1.006311992879972]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - position: [0.4109846638053901, -0.07470917311874409, 0.456311992879972]
          orientation: [0, 0, -0.01316826341356711, 0.9999132946604276]
      id: side_frontA
    - primitive_poses:
        - position: [0.4109846638053901, -0.07470917311874409, 0.756311992879972]
          orientation: [0, 0, -0.01316826341356711, 0.9999132946604276]
      id: side_frontB
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
    - primitive_poses:
        - position: [0.7516462964340884, -0.4338047760641851, 0.6563119928799721]
          orientation: [0, 0, -0.01316826341356711, 0.9999132946604276]
      id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
    - id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.01316826341356711, 0.9999132946604276]
          position: [0.7700802667508311, 0.2659524595099542, 0.6563119928799721]
robot_model_name: panda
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
robot_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]