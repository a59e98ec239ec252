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
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.09231589413459201, 0.9957297704147098]
          position: [0.7658669184048449, 0.04973896181532322, 0.3028775715622147]
      id: Cube1
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
    - id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.09231589413459201, 0.9957297704147098]
          position: [0.7658669184048449, 0.04973896181532322, 0.2228775715622147]
    - id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      primitive_poses:
        - position: [1.109901361387936, 0.1140841406659094, 0.5828775715622149]
          orientation: [0, 0, 0.09231589413459201, 0.9957297704147098]
    - id: side_cap
      primitive_poses:
        - orientation: [0, 0, 0.09231589413459201, 0.9957297704147098]
          position: [0.8150146959738579, 0.05893113022254981, 0.9328775715622147]
      primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
    - id: side_frontA
      primitive_poses:
        - position: [0.4218324754217533, -0.01460621703526294, 0.3828775715622147]
          orientation: [0, 0, 0.09231589413459201, 0.9957297704147098]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - primitive_poses:
        - position: [0.4218324754217533, -0.01460621703526294, 0.6828775715622147]
          orientation: [0, 0, 0.09231589413459201, 0.9957297704147098]
      id: side_frontB
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
    - id: side_left
      primitive_poses:
        - orientation: [0, 0, 0.09231589413459201, 0.9957297704147098]
          position: [0.830212097255431, -0.2942954811677683, 0.5828775715622149]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.09231589413459201, 0.9957297704147098]
          position: [0.7015217395542588, 0.3937734047984148, 0.5828775715622149]
      id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
name: ""
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]