name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
robot_model_name: panda
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.09940803062208536, 0.9950467544029469]
          position: [0.7678515078728712, -0.06370226637033688, 0.2638221085529985]
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      id: Cube1
    - primitive_poses:
        - orientation: [0, 0, -0.09940803062208536, 0.9950467544029469]
          position: [0.7678515078728712, -0.06370226637033688, 0.1838221085529985]
      id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - id: side_back
      primitive_poses:
        - orientation: [0, 0, -0.09940803062208536, 0.9950467544029469]
          position: [1.110934138286358, -0.1329432131328032, 0.5438221085529986]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.09940803062208536, 0.9950467544029469]
          position: [0.8168633122176548, -0.07359383019354634, 0.8938221085529985]
      id: side_cap
    - id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - position: [0.4247688774593841, 0.005538680392129486, 0.3438221085529985]
          orientation: [0, 0, -0.09940803062208536, 0.9950467544029469]
    - id: side_frontB
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - position: [0.4247688774593841, 0.005538680392129486, 0.6438221085529985]
          orientation: [0, 0, -0.09940803062208536, 0.9950467544029469]
    - primitive_poses:
        - orientation: [0, 0, -0.09940803062208536, 0.9950467544029469]
          position: [0.6986105611104048, -0.4067848967838238, 0.5438221085529986]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_left
    - primitive_poses:
        - position: [0.8370924546353375, 0.2793803640431501, 0.5438221085529986]
          orientation: [0, 0, -0.09940803062208536, 0.9950467544029469]
      id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]