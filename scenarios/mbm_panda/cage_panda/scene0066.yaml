robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
name: ""
world:
  collision_objects:
    - id: Cube1
      primitive_poses:
        - position: [0.6954952510878887, 0.3064190069965392, 0.3750633179809441]
          orientation: [0, 0, 0.1365027302176512, 0.9906396946635679]
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
    - id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - position: [0.6954952510878887, 0.3064190069965392, 0.295063317980944]
          orientation: [0, 0, 0.1365027302176512, 0.9906396946635679]
    - primitive_poses:
        - position: [1.032452154338078, 0.4010765230850293, 0.6550633179809442]
          orientation: [0, 0, 0.1365027302176512, 0.9906396946635679]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      id: side_back
    - primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      id: side_cap
      primitive_poses:
        - orientation: [0, 0, 0.1365027302176512, 0.9906396946635679]
          position: [0.7436319515522013, 0.3199415092948949, 1.005063317980944]
    - id: side_frontA
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.1365027302176512, 0.9906396946635679]
          position: [0.3585383478376996, 0.211761490908049, 0.455063317980944]
    - primitive_poses:
        - orientation: [0, 0, 0.1365027302176512, 0.9906396946635679]
          position: [0.3585383478376996, 0.211761490908049, 0.7550633179809441]
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      id: side_frontB
    - primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_left
      primitive_poses:
        - orientation: [0, 0, 0.1365027302176512, 0.9906396946635679]
          position: [0.7901527671763788, -0.03053789625364983, 0.6550633179809442]
    - id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - position: [0.6008377349993985, 0.6433759102467282, 0.6550633179809442]
          orientation: [0, 0, 0.1365027302176512, 0.9906396946635679]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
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