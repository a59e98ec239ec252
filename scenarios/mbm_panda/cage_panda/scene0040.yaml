robot_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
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
    - primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
      id: Cube1
      primitive_poses:
        - orientation: [0, 0, -0.009819467528603831, 0.9999517878665224]
          position: [0.7342897410944305, -0.106642231124976, 0.3585854332418842]
    - primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: base
      primitive_poses:
        - orientation: [0, 0, -0.009819467528603831, 0.9999517878665224]
          position: [0.7342897410944305, -0.106642231124976, 0.2785854332418842]
    - primitive_poses:
        - position: [1.084222245734649, -0.1135155270027632, 0.6385854332418843]
          orientation: [0, 0, -0.009819467528603831, 0.9999517878665224]
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      id: side_back
    - primitive_poses:
        - position: [0.7842800989001759, -0.1076241305360884, 0.9885854332418842]
          orientation: [0, 0, -0.009819467528603831, 0.9999517878665224]
      id: side_cap
      primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.009819467528603831, 0.9999517878665224]
          position: [0.3843572364542122, -0.09976893524718869, 0.4385854332418841]
      id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - primitive_poses:
        - orientation: [0, 0, -0.009819467528603831, 0.9999517878665224]
          position: [0.3843572364542122, -0.09976893524718869, 0.7385854332418842]
      id: side_frontB
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.009819467528603831, 0.9999517878665224]
          position: [0.7274164452166432, -0.4565747357651941, 0.6385854332418843]
      id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
    - primitive_poses:
        - position: [0.7411630369722177, 0.2432902735152423, 0.6385854332418843]
          orientation: [0, 0, -0.009819467528603831, 0.9999517878665224]
      id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_model_name: panda
name: ""