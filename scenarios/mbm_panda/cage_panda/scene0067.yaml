robot_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      id: Cube1
      primitive_poses:
        - orientation: [0, 0, -0.03760155699277014, 0.9992928113980003]
          position: [0.7803364080001527, -0.1493113200727493, 0.3959357502519145]
    - primitive_poses:
        - orientation: [0, 0, -0.03760155699277014, 0.9992928113980003]
          position: [0.7803364080001527, -0.1493113200727493, 0.3159357502519145]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: base
    - primitive_poses:
        - position: [1.129346694038356, -0.1756137959929225, 0.6759357502519145]
          orientation: [0, 0, -0.03760155699277014, 0.9992928113980003]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      id: side_back
    - primitive_poses:
        - orientation: [0, 0, -0.03760155699277014, 0.9992928113980003]
          position: [0.8301950202913246, -0.153068816632774, 1.025935750251914]
      id: side_cap
      primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
    - primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      id: side_frontA
      primitive_poses:
        - position: [0.4313261219619491, -0.1230088441525761, 0.4759357502519145]
          orientation: [0, 0, -0.03760155699277014, 0.9992928113980003]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.03760155699277014, 0.9992928113980003]
          position: [0.4313261219619491, -0.1230088441525761, 0.7759357502519144]
      id: side_frontB
    - id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.03760155699277014, 0.9992928113980003]
          position: [0.7540339320799795, -0.4983216061109529, 0.6759357502519145]
    - primitive_poses:
        - position: [0.8066388839203259, 0.1996989659654543, 0.6759357502519145]
          orientation: [0, 0, -0.03760155699277014, 0.9992928113980003]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_right
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
name: ""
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