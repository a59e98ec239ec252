fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
robot_model_name: panda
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
world:
  collision_objects:
    - primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
      primitive_poses:
        - position: [0.776790470484334, 0.02202631905359909, 0.2754165646817951]
          orientation: [0, 0, -0.02916618541095156, 0.9995745763216339]
      id: Cube1
    - id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.02916618541095156, 0.9995745763216339]
          position: [0.776790470484334, 0.02202631905359909, 0.1954165646817951]
    - primitive_poses:
        - orientation: [0, 0, -0.02916618541095156, 0.9995745763216339]
          position: [1.126195004024336, 0.001618674856049995, 0.5554165646817952]
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      id: side_back
    - primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.02916618541095156, 0.9995745763216339]
          position: [0.8267054038471913, 0.01911094131109208, 0.9054165646817951]
      id: side_cap
    - id: side_frontA
      primitive_poses:
        - position: [0.4273859369443321, 0.04243396325114818, 0.3554165646817951]
          orientation: [0, 0, -0.02916618541095156, 0.9995745763216339]
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.02916618541095156, 0.9995745763216339]
          position: [0.4273859369443321, 0.04243396325114818, 0.6554165646817951]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      id: side_frontB
    - primitive_poses:
        - orientation: [0, 0, -0.02916618541095156, 0.9995745763216339]
          position: [0.756382826286785, -0.3273782144864027, 0.5554165646817952]
      id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.02916618541095156, 0.9995745763216339]
          position: [0.7971981146818831, 0.3714308525936009, 0.5554165646817952]
      id: side_right