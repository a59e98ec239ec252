fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
name: ""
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
robot_model_name: panda
world:
  collision_objects:
    - id: Cube1
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.05112087436841189, 0.9986924732888544]
          position: [0.8513028277631873, -0.01380835179944434, 0.3181825255218557]
    - primitive_poses:
        - position: [0.8513028277631873, -0.01380835179944434, 0.2381825255218557]
          orientation: [0, 0, 0.05112087436841189, 0.9986924732888544]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: base
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      primitive_poses:
        - position: [1.199473487105854, 0.0219294709223303, 0.5981825255218558]
          orientation: [0, 0, 0.05112087436841189, 0.9986924732888544]
      id: side_back
    - primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
      id: side_cap
      primitive_poses:
        - position: [0.9010414933835682, -0.008702948553476544, 0.9481825255218557]
          orientation: [0, 0, 0.05112087436841189, 0.9986924732888544]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - position: [0.503132168420521, -0.049546174521219, 0.3981825255218557]
          orientation: [0, 0, 0.05112087436841189, 0.9986924732888544]
      id: side_frontA
    - primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      id: side_frontB
      primitive_poses:
        - orientation: [0, 0, 0.05112087436841189, 0.9986924732888544]
          position: [0.503132168420521, -0.049546174521219, 0.6981825255218557]
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [0.8870406504849619, -0.3619790111421106, 0.5981825255218558]
          orientation: [0, 0, 0.05112087436841189, 0.9986924732888544]
      id: side_left
    - primitive_poses:
        - orientation: [0, 0, 0.05112087436841189, 0.9986924732888544]
          position: [0.8155650050414127, 0.334362307543222, 0.5981825255218558]
      id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
robot_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]