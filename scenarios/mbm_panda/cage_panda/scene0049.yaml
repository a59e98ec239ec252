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
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
      primitive_poses:
        - orientation: [0, 0, -0.06131320536349719, 0.9981185755450369]
          position: [0.7975848697638611, 0.001660264929612187, 0.262783047398769]
      id: Cube1
    - primitive_poses:
        - orientation: [0, 0, -0.06131320536349719, 0.9981185755450369]
          position: [0.7975848697638611, 0.001660264929612187, 0.182783047398769]
      id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.06131320536349719, 0.9981185755450369]
          position: [1.144953353357499, -0.04117822951004768, 0.5427830473987691]
      id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - primitive_poses:
        - position: [0.8472089388486664, -0.004459519990339222, 0.892783047398769]
          orientation: [0, 0, -0.06131320536349719, 0.9981185755450369]
      id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
    - primitive_poses:
        - position: [0.4502163861702235, 0.04449875936927208, 0.342783047398769]
          orientation: [0, 0, -0.06131320536349719, 0.9981185755450369]
      id: side_frontA
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
    - id: side_frontB
      primitive_poses:
        - orientation: [0, 0, -0.06131320536349719, 0.9981185755450369]
          position: [0.4502163861702235, 0.04449875936927208, 0.642783047398769]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_left
      primitive_poses:
        - orientation: [0, 0, -0.06131320536349719, 0.9981185755450369]
          position: [0.7547463753242012, -0.3457082186640253, 0.5427830473987691]
    - primitive_poses:
        - position: [0.840423364203521, 0.3490287485232497, 0.5427830473987691]
          orientation: [0, 0, -0.06131320536349719, 0.9981185755450369]
      id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]