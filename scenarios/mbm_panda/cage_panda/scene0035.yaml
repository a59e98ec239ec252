fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
world:
  collision_objects:
    - id: Cube1
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
      primitive_poses:
        - orientation: [0, 0, -0.04156191735347204, 0.999135930204646]
          position: [0.7251457969780446, -0.163642559960335, 0.279113116209483]
    - primitive_poses:
        - position: [0.7251457969780446, -0.163642559960335, 0.199113116209483]
          orientation: [0, 0, -0.04156191735347204, 0.999135930204646]
      id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - id: side_back
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.04156191735347204, 0.999135930204646]
          position: [1.073936621896177, -0.1927107634295699, 0.5591131162094831]
    - primitive_poses:
        - orientation: [0, 0, -0.04156191735347204, 0.999135930204646]
          position: [0.7749730576806348, -0.16779516045594, 0.909113116209483]
      id: side_cap
      primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
    - primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      id: side_frontA
      primitive_poses:
        - orientation: [0, 0, -0.04156191735347204, 0.999135930204646]
          position: [0.3763549720599124, -0.1345743564911001, 0.3591131162094829]
    - primitive_poses:
        - orientation: [0, 0, -0.04156191735347204, 0.999135930204646]
          position: [0.3763549720599124, -0.1345743564911001, 0.659113116209483]
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      id: side_frontB
    - id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.04156191735347204, 0.999135930204646]
          position: [0.6960775935088097, -0.5124333848784671, 0.5591131162094831]
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_right
      primitive_poses:
        - orientation: [0, 0, -0.04156191735347204, 0.999135930204646]
          position: [0.7542140004472795, 0.1851482649577972, 0.5591131162094831]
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