name: ""
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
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
      primitive_poses:
        - orientation: [0, 0, 0.06753174640241319, 0.9977171258567431]
          position: [0.7406413532676852, 0.03404436860644869, 0.3430856858413073]
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: base
      primitive_poses:
        - orientation: [0, 0, 0.06753174640241319, 0.9977171258567431]
          position: [0.7406413532676852, 0.03404436860644869, 0.2630856858413073]
    - primitive_poses:
        - orientation: [0, 0, 0.06753174640241319, 0.9977171258567431]
          position: [1.087448977527173, 0.08120867455374017, 0.6230856858413074]
      id: side_back
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
    - id: side_cap
      primitive_poses:
        - position: [0.7901852995904691, 0.0407821265989189, 0.9730856858413073]
          orientation: [0, 0, 0.06753174640241319, 0.9977171258567431]
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
    - primitive_poses:
        - position: [0.3938337290081971, -0.01311993734084281, 0.4230856858413072]
          orientation: [0, 0, 0.06753174640241319, 0.9977171258567431]
      id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - id: side_frontB
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.06753174640241319, 0.9977171258567431]
          position: [0.3938337290081971, -0.01311993734084281, 0.7230856858413073]
    - primitive_poses:
        - position: [0.7878056592149767, -0.3127632556530394, 0.6230856858413074]
          orientation: [0, 0, 0.06753174640241319, 0.9977171258567431]
      id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
    - primitive_poses:
        - position: [0.6934770473203937, 0.3808519928659367, 0.6230856858413074]
          orientation: [0, 0, 0.06753174640241319, 0.9977171258567431]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_right
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world