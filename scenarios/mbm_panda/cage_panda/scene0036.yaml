robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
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
name: ""
world:
  collision_objects:
    - id: Cube1
      primitive_poses:
        - orientation: [0, 0, -0.02423958841919796, 0.9997061780109533]
          position: [0.768307472256609, 0.06083985838955599, 0.2656040418911121]
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
    - primitive_poses:
        - orientation: [0, 0, -0.02423958841919796, 0.9997061780109533]
          position: [0.768307472256609, 0.06083985838955599, 0.1856040418911121]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: base
    - id: side_back
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.02423958841919796, 0.9997061780109533]
          position: [1.117896181903897, 0.04387713198297552, 0.5456040418911121]
    - id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.02423958841919796, 0.9997061780109533]
          position: [0.8182487164919358, 0.05841661176004449, 0.895604041891112]
    - primitive_poses:
        - orientation: [0, 0, -0.02423958841919796, 0.9997061780109533]
          position: [0.4187187626093216, 0.07780258479613646, 0.345604041891112]
      id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - id: side_frontB
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - position: [0.4187187626093216, 0.07780258479613646, 0.645604041891112]
          orientation: [0, 0, -0.02423958841919796, 0.9997061780109533]
    - id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - position: [0.7513447458500285, -0.2887488512577315, 0.5456040418911121]
          orientation: [0, 0, -0.02423958841919796, 0.9997061780109533]
    - id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - position: [0.7852701986631895, 0.4104285680368435, 0.5456040418911121]
          orientation: [0, 0, -0.02423958841919796, 0.9997061780109533]