world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.05323339424051738, 0.9985820976452731]
          position: [0.8460968723044128, -0.169719851957941, 0.307762534844587]
      id: Cube1
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
    - primitive_poses:
        - position: [0.8460968723044128, -0.169719851957941, 0.227762534844587]
          orientation: [0, 0, -0.05323339424051738, 0.9985820976452731]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: base
    - id: side_back
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      primitive_poses:
        - position: [1.194113216320756, -0.2069303920977725, 0.5877625348445871]
          orientation: [0, 0, -0.05323339424051738, 0.9985820976452731]
    - id: side_cap
      primitive_poses:
        - position: [0.8958134928781761, -0.1750356434064883, 0.9377625348445869]
          orientation: [0, 0, -0.05323339424051738, 0.9985820976452731]
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
    - id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.05323339424051738, 0.9985820976452731]
          position: [0.4980805282880693, -0.1325093118181094, 0.3877625348445869]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - position: [0.4980805282880693, -0.1325093118181094, 0.6877625348445869]
          orientation: [0, 0, -0.05323339424051738, 0.9985820976452731]
      id: side_frontB
    - id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.05323339424051738, 0.9985820976452731]
          position: [0.8088863321645812, -0.5177361959742846, 0.5877625348445871]
    - primitive_poses:
        - position: [0.8833074124442444, 0.1782964920584025, 0.5877625348445871]
          orientation: [0, 0, -0.05323339424051738, 0.9985820976452731]
      id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
robot_model_name: panda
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
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
name: ""
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]