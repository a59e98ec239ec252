fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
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
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.03767688687447919, 0.9992899740292843]
          position: [0.7466840313678395, 0.1421705502410624, 0.2402015724736338]
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
      id: Cube1
    - primitive_poses:
        - position: [0.7466840313678395, 0.1421705502410624, 0.1602015724736338]
          orientation: [0, 0, 0.03767688687447919, 0.9992899740292843]
      id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - id: side_back
      primitive_poses:
        - position: [1.095690347904653, 0.1685256449554742, 0.520201572473634]
          orientation: [0, 0, 0.03767688687447919, 0.9992899740292843]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - primitive_poses:
        - orientation: [0, 0, 0.03767688687447919, 0.9992899740292843]
          position: [0.7965420765873842, 0.1459355637716926, 0.8702015724736338]
      id: side_cap
      primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
    - id: side_frontA
      primitive_poses:
        - position: [0.397677714831026, 0.1158154555266506, 0.3202015724736338]
          orientation: [0, 0, 0.03767688687447919, 0.9992899740292843]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - id: side_frontB
      primitive_poses:
        - position: [0.397677714831026, 0.1158154555266506, 0.6202015724736338]
          orientation: [0, 0, 0.03767688687447919, 0.9992899740292843]
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
    - primitive_poses:
        - position: [0.7730391260822512, -0.206835766295751, 0.520201572473634]
          orientation: [0, 0, 0.03767688687447919, 0.9992899740292843]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_left
    - id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - position: [0.7203289366534277, 0.4911768667778758, 0.520201572473634]
          orientation: [0, 0, 0.03767688687447919, 0.9992899740292843]
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
name: ""