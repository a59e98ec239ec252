world:
  collision_objects:
    - id: Cube1
      primitive_poses:
        - orientation: [0, 0, -0.02007917667912386, 0.999798393009255]
          position: [0.7426921914389301, -0.1191288168042352, 0.3051086394656247]
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: base
      primitive_poses:
        - orientation: [0, 0, -0.02007917667912386, 0.999798393009255]
          position: [0.7426921914389301, -0.1191288168042352, 0.2251086394656246]
    - primitive_poses:
        - orientation: [0, 0, -0.02007917667912386, 0.999798393009255]
          position: [1.092409970103652, -0.1331814068079511, 0.5851086394656247]
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      id: side_back
    - id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.02007917667912386, 0.999798393009255]
          position: [0.7926518741053188, -0.1211363296619089, 0.9351086394656246]
    - primitive_poses:
        - orientation: [0, 0, -0.02007917667912386, 0.999798393009255]
          position: [0.392974412774208, -0.1050762268005194, 0.3851086394656246]
      id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - primitive_poses:
        - position: [0.392974412774208, -0.1050762268005194, 0.6851086394656246]
          orientation: [0, 0, -0.02007917667912386, 0.999798393009255]
      id: side_frontB
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.02007917667912386, 0.999798393009255]
          position: [0.7286396014352142, -0.4688465954689572, 0.5851086394656247]
      id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
    - primitive_poses:
        - position: [0.7567447814426459, 0.2305889618604867, 0.5851086394656247]
          orientation: [0, 0, -0.02007917667912386, 0.999798393009255]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_right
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_model_name: panda
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]