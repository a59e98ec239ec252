name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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
    - primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
      primitive_poses:
        - orientation: [0, 0, -0.2381435479316523, 0.9712299679162113]
          position: [0.6330410778608212, -0.4196369386499169, 0.3986491889811524]
      id: Cube1
    - id: base
      primitive_poses:
        - position: [0.6330410778608212, -0.4196369386499169, 0.3186491889811524]
          orientation: [0, 0, -0.2381435479316523, 0.9712299679162113]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      id: side_back
      primitive_poses:
        - position: [0.9433424332657885, -0.5815414439418948, 0.6786491889811525]
          orientation: [0, 0, -0.2381435479316523, 0.9712299679162113]
    - id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.2381435479316523, 0.9712299679162113]
          position: [0.6773698429186736, -0.442766153691628, 1.028649188981152]
    - id: side_frontA
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [0.3227397224558538, -0.2577324333579389, 0.4786491889811524]
          orientation: [0, 0, -0.2381435479316523, 0.9712299679162113]
    - id: side_frontB
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.2381435479316523, 0.9712299679162113]
          position: [0.3227397224558538, -0.2577324333579389, 0.7786491889811523]
    - id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.2381435479316523, 0.9712299679162113]
          position: [0.4711365725688432, -0.7299382940548842, 0.6786491889811525]
    - primitive_poses:
        - position: [0.7949455831527992, -0.1093355832449496, 0.6786491889811525]
          orientation: [0, 0, -0.2381435479316523, 0.9712299679162113]
      id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]