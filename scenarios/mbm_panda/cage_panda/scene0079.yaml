fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
name: ""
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
world:
  collision_objects:
    - id: Cube1
      primitive_poses:
        - orientation: [0, 0, 0.05999203631162837, 0.9981988557292502]
          position: [0.8701095796011515, 0.02542831954481761, 0.2576202964659202]
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.05999203631162837, 0.9981988557292502]
          position: [0.8701095796011515, 0.02542831954481761, 0.1776202964659202]
      id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - primitive_poses:
        - position: [1.21759024850658, 0.06734710694421214, 0.5376202964659202]
          orientation: [0, 0, 0.05999203631162837, 0.9981988557292502]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      id: side_back
    - id: side_cap
      primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.05999203631162837, 0.9981988557292502]
          position: [0.9197496751590699, 0.03141671774473111, 0.8876202964659201]
    - id: side_frontA
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.05999203631162837, 0.9981988557292502]
          position: [0.5226289106957226, -0.01649046785457694, 0.3376202964659202]
    - primitive_poses:
        - orientation: [0, 0, 0.05999203631162837, 0.9981988557292502]
          position: [0.5226289106957226, -0.01649046785457694, 0.6376202964659201]
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      id: side_frontB
    - id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [0.9120283670005461, -0.3220523493606114, 0.5376202964659202]
          orientation: [0, 0, 0.05999203631162837, 0.9981988557292502]
    - id: side_right
      primitive_poses:
        - orientation: [0, 0, 0.05999203631162837, 0.9981988557292502]
          position: [0.828190792201757, 0.3729089884502466, 0.5376202964659202]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]