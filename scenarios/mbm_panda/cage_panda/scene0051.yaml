robot_model_name: panda
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
world:
  collision_objects:
    - primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      id: Cube1
      primitive_poses:
        - position: [0.7584130503046814, -0.1371872756995964, 0.3000702269339018]
          orientation: [0, 0, -0.02599596677851745, 0.9996620477497634]
    - primitive_poses:
        - orientation: [0, 0, -0.02599596677851745, 0.9996620477497634]
          position: [0.7584130503046814, -0.1371872756995964, 0.2200702269339018]
      id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - id: side_back
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      primitive_poses:
        - position: [1.107939997102557, -0.1553783026677297, 0.5800702269339019]
          orientation: [0, 0, -0.02599596677851745, 0.9996620477497634]
    - id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.02599596677851745, 0.9996620477497634]
          position: [0.8083454712758064, -0.1397859938379011, 0.9300702269339017]
    - id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.02599596677851745, 0.9996620477497634]
          position: [0.4088861035068062, -0.1189962487314631, 0.3800702269339017]
    - id: side_frontB
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - position: [0.4088861035068062, -0.1189962487314631, 0.6800702269339017]
          orientation: [0, 0, -0.02599596677851745, 0.9996620477497634]
    - primitive_poses:
        - orientation: [0, 0, -0.02599596677851745, 0.9996620477497634]
          position: [0.7402220233365481, -0.4867142224974715, 0.5800702269339019]
      id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
    - id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.02599596677851745, 0.9996620477497634]
          position: [0.7766040772728148, 0.2123396710982788, 0.5800702269339019]
robot_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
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