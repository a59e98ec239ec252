robot_model_name: panda
world:
  collision_objects:
    - id: Cube1
      primitive_poses:
        - orientation: [0, 0, 0.04900137605291895, 0.9987987110248593]
          position: [0.7805047668161907, -0.01254267775171911, 0.3394769119028365]
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
    - primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: base
      primitive_poses:
        - orientation: [0, 0, 0.04900137605291895, 0.9987987110248593]
          position: [0.7805047668161907, -0.01254267775171911, 0.2594769119028365]
    - primitive_poses:
        - orientation: [0, 0, 0.04900137605291895, 0.9987987110248593]
          position: [1.128823972417635, 0.02171708011635078, 0.6194769119028366]
      id: side_back
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
    - primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
      primitive_poses:
        - position: [0.8302646533306828, -0.007648426627709121, 0.9694769119028365]
          orientation: [0, 0, 0.04900137605291895, 0.9987987110248593]
      id: side_cap
    - id: side_frontA
      primitive_poses:
        - position: [0.4321855612147464, -0.046802435619789, 0.4194769119028365]
          orientation: [0, 0, 0.04900137605291895, 0.9987987110248593]
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
    - id: side_frontB
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.04900137605291895, 0.9987987110248593]
          position: [0.4321855612147464, -0.046802435619789, 0.7194769119028365]
    - id: side_left
      primitive_poses:
        - position: [0.8147645246842606, -0.3608618833531634, 0.6194769119028366]
          orientation: [0, 0, 0.04900137605291895, 0.9987987110248593]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_right
      primitive_poses:
        - position: [0.7462450089481208, 0.3357765278497251, 0.6194769119028366]
          orientation: [0, 0, 0.04900137605291895, 0.9987987110248593]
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
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
name: ""
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []