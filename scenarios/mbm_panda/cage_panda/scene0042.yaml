robot_model_name: panda
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
world:
  collision_objects:
    - id: Cube1
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      primitive_poses:
        - position: [0.7307940786659597, 0.2451240929174375, 0.2761352884740488]
          orientation: [0, 0, 0.0963427609071786, 0.9953482166662992]
    - id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.0963427609071786, 0.9953482166662992]
          position: [0.7307940786659597, 0.2451240929174375, 0.1961352884740488]
    - id: side_back
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      primitive_poses:
        - position: [1.074296729360507, 0.312250309597805, 0.5561352884740489]
          orientation: [0, 0, 0.0963427609071786, 0.9953482166662992]
    - primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
      id: side_cap
      primitive_poses:
        - position: [0.7798658859080378, 0.2547135524432043, 0.9061352884740488]
          orientation: [0, 0, 0.0963427609071786, 0.9953482166662992]
    - id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.0963427609071786, 0.9953482166662992]
          position: [0.3872914279714121, 0.17799787623707, 0.3561352884740487]
    - id: side_frontB
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.0963427609071786, 0.9953482166662992]
          position: [0.3872914279714121, 0.17799787623707, 0.6561352884740488]
    - primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - position: [0.7979202953463271, -0.09837855777711005, 0.5561352884740489]
          orientation: [0, 0, 0.0963427609071786, 0.9953482166662992]
      id: side_left
    - id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - position: [0.6636678619855922, 0.588626743611985, 0.5561352884740489]
          orientation: [0, 0, 0.0963427609071786, 0.9953482166662992]
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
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