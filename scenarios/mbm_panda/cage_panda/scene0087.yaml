robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - primitive_poses:
        - position: [0.7900385818026077, -0.07781682535142984, 0.3037234539949026]
          orientation: [0, 0, 0.01022483783792914, 0.9999477249792551]
      id: Cube1
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
    - id: base
      primitive_poses:
        - position: [0.7900385818026077, -0.07781682535142984, 0.2237234539949026]
          orientation: [0, 0, 0.01022483783792914, 0.9999477249792551]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - id: side_back
      primitive_poses:
        - orientation: [0, 0, 0.01022483783792914, 0.9999477249792551]
          position: [1.139965398686439, -0.07065981301740651, 0.5837234539949028]
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
    - id: side_cap
      primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
      primitive_poses:
        - position: [0.8400281270717265, -0.07679439501799792, 0.9337234539949026]
          orientation: [0, 0, 0.01022483783792914, 0.9999477249792551]
    - primitive_poses:
        - position: [0.4401117649187761, -0.08497383768545316, 0.3837234539949026]
          orientation: [0, 0, 0.01022483783792914, 0.9999477249792551]
      id: side_frontA
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.01022483783792914, 0.9999477249792551]
          position: [0.4401117649187761, -0.08497383768545316, 0.6837234539949026]
      id: side_frontB
    - id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.01022483783792914, 0.9999477249792551]
          position: [0.7971955941366311, -0.4277436422352615, 0.5837234539949028]
    - primitive_poses:
        - position: [0.7828815694685844, 0.2721099915324018, 0.5837234539949028]
          orientation: [0, 0, 0.01022483783792914, 0.9999477249792551]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_right
name: ""