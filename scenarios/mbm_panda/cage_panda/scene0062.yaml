robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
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
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
world:
  collision_objects:
    - primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
      primitive_poses:
        - orientation: [0, 0, -0.1725370863694155, 0.9850030222426492]
          position: [0.712768384243575, -0.3506339555000375, 0.3130346597326317]
      id: Cube1
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: base
      primitive_poses:
        - orientation: [0, 0, -0.1725370863694155, 0.9850030222426492]
          position: [0.712768384243575, -0.3506339555000375, 0.2330346597326317]
    - id: side_back
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.1725370863694155, 0.9850030222426492]
          position: [1.041930051922582, -0.4695986415660082, 0.5930346597326317]
    - id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.1725370863694155, 0.9850030222426492]
          position: [0.7597914796262902, -0.3676289106523191, 0.9430346597326316]
    - id: side_frontA
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.1725370863694155, 0.9850030222426492]
          position: [0.383606716564568, -0.2316692694340668, 0.3930346597326316]
    - id: side_frontB
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.1725370863694155, 0.9850030222426492]
          position: [0.383606716564568, -0.2316692694340668, 0.6930346597326316]
    - primitive_poses:
        - position: [0.5938036981776044, -0.6797956231790445, 0.5930346597326317]
          orientation: [0, 0, -0.1725370863694155, 0.9850030222426492]
      id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
    - primitive_poses:
        - orientation: [0, 0, -0.1725370863694155, 0.9850030222426492]
          position: [0.8317330703095457, -0.02147228782103058, 0.5930346597326317]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_right