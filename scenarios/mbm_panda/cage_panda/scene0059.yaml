name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
world:
  collision_objects:
    - primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
      id: Cube1
      primitive_poses:
        - orientation: [0, 0, -0.03890627134345444, 0.9992428643979148]
          position: [0.8445339305044455, -0.1429180867439097, 0.270602076835853]
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: base
      primitive_poses:
        - position: [0.8445339305044455, -0.1429180867439097, 0.190602076835853]
          orientation: [0, 0, -0.03890627134345444, 0.9992428643979148]
    - primitive_poses:
        - position: [1.19347434193955, -0.1701318565581028, 0.550602076835853]
          orientation: [0, 0, -0.03890627134345444, 0.9992428643979148]
      id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
      primitive_poses:
        - position: [0.8943825607094604, -0.1468057681459373, 0.9006020768358529]
          orientation: [0, 0, -0.03890627134345444, 0.9992428643979148]
      id: side_cap
    - id: side_frontA
      primitive_poses:
        - orientation: [0, 0, -0.03890627134345444, 0.9992428643979148]
          position: [0.4955935190693408, -0.1157043169297165, 0.350602076835853]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - id: side_frontB
      primitive_poses:
        - orientation: [0, 0, -0.03890627134345444, 0.9992428643979148]
          position: [0.4955935190693408, -0.1157043169297165, 0.6506020768358529]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - id: side_left
      primitive_poses:
        - orientation: [0, 0, -0.03890627134345444, 0.9992428643979148]
          position: [0.8173201606902525, -0.4918584981790143, 0.550602076835853]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.03890627134345444, 0.9992428643979148]
          position: [0.8717477003186387, 0.206022324691195, 0.550602076835853]
      id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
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