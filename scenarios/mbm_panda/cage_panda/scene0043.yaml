name: ""
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.05040048508006063, 0.9987290879431192]
          position: [0.7625533291595807, -0.01023783231259265, 0.2929158608879718]
      id: Cube1
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
    - primitive_poses:
        - orientation: [0, 0, 0.05040048508006063, 0.9987290879431192]
          position: [0.7625533291595807, -0.01023783231259265, 0.2129158608879718]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: base
    - primitive_poses:
        - position: [1.110775182932167, 0.02499766903453715, 0.5729158608879719]
          orientation: [0, 0, 0.05040048508006063, 0.9987290879431192]
      id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      primitive_poses:
        - position: [0.8122993082699502, -0.005204189263002687, 0.9229158608879717]
          orientation: [0, 0, 0.05040048508006063, 0.9987290879431192]
      id: side_cap
    - primitive_poses:
        - position: [0.4143314753869946, -0.04547333365972248, 0.3729158608879718]
          orientation: [0, 0, 0.05040048508006063, 0.9987290879431192]
      id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - id: side_frontB
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.05040048508006063, 0.9987290879431192]
          position: [0.4143314753869946, -0.04547333365972248, 0.6729158608879717]
    - id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.05040048508006063, 0.9987290879431192]
          position: [0.7977888305067106, -0.3584596860851789, 0.5729158608879719]
    - id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [0.7273178278124509, 0.3379840214599935, 0.5729158608879719]
          orientation: [0, 0, 0.05040048508006063, 0.9987290879431192]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: panda