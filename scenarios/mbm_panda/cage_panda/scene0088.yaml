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
    - id: Cube1
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
      primitive_poses:
        - orientation: [0, 0, -0.04267070987828853, 0.9990891904722435]
          position: [0.8421143767485596, -0.1512249148668484, 0.3352415439277507]
    - primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [0.8421143767485596, -0.1512249148668484, 0.2552415439277507]
          orientation: [0, 0, -0.04267070987828853, 0.9990891904722435]
      id: base
    - primitive_poses:
        - orientation: [0, 0, -0.04267070987828853, 0.9990891904722435]
          position: [1.190839824111498, -0.1810672063592711, 0.6152415439277509]
      id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
      id: side_cap
      primitive_poses:
        - position: [0.8919322978004078, -0.155488099365766, 0.9652415439277507]
          orientation: [0, 0, -0.04267070987828853, 0.9990891904722435]
    - id: side_frontA
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.04267070987828853, 0.9990891904722435]
          position: [0.4933889293856216, -0.1213826233744258, 0.4152415439277507]
    - id: side_frontB
      primitive_poses:
        - position: [0.4933889293856216, -0.1213826233744258, 0.7152415439277507]
          orientation: [0, 0, -0.04267070987828853, 0.9990891904722435]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - primitive_poses:
        - orientation: [0, 0, -0.04267070987828853, 0.9990891904722435]
          position: [0.8122720852561369, -0.4999503622297865, 0.6152415439277509]
      id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.04267070987828853, 0.9990891904722435]
          position: [0.8719566682409823, 0.1975005324960896, 0.6152415439277509]
      id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
robot_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""
robot_model_name: panda