name: ""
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
world:
  collision_objects:
    - primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
      id: Cube1
      primitive_poses:
        - position: [0.73711292971134, 0.1703369013470561, 0.264687656717822]
          orientation: [0, 0, 0.04404244409474176, 0.9990296607799798]
    - id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - position: [0.73711292971134, 0.1703369013470561, 0.184687656717822]
          orientation: [0, 0, 0.04404244409474176, 0.9990296607799798]
    - primitive_poses:
        - position: [1.085755113894053, 0.2011366969357799, 0.544687656717822]
          orientation: [0, 0, 0.04404244409474176, 0.9990296607799798]
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      id: side_back
    - id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      primitive_poses:
        - position: [0.7869189560231561, 0.1747368721454453, 0.8946876567178219]
          orientation: [0, 0, 0.04404244409474176, 0.9990296607799798]
    - primitive_poses:
        - orientation: [0, 0, 0.04404244409474176, 0.9990296607799798]
          position: [0.3884707455286269, 0.1395371057583324, 0.344687656717822]
      id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - id: side_frontB
      primitive_poses:
        - orientation: [0, 0, 0.04404244409474176, 0.9990296607799798]
          position: [0.3884707455286269, 0.1395371057583324, 0.6446876567178219]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - primitive_poses:
        - position: [0.7679127253000638, -0.1783052828356569, 0.544687656717822]
          orientation: [0, 0, 0.04404244409474176, 0.9990296607799798]
      id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
    - id: side_right
      primitive_poses:
        - orientation: [0, 0, 0.04404244409474176, 0.9990296607799798]
          position: [0.7063131341226162, 0.5189790855297691, 0.544687656717822]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []