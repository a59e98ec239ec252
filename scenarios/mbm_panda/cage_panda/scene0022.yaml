name: ""
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.02138363978495533, 0.9997713438329523]
          position: [0.7927174464297136, -0.03859561354204637, 0.3577955895219564]
      id: Cube1
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
    - primitive_poses:
        - position: [0.7927174464297136, -0.03859561354204637, 0.2777955895219564]
          orientation: [0, 0, 0.02138363978495533, 0.9997713438329523]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: base
    - primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      id: side_back
      primitive_poses:
        - orientation: [0, 0, 0.02138363978495533, 0.9997713438329523]
          position: [1.142397364394397, -0.02363048834335518, 0.6377955895219565]
    - id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      primitive_poses:
        - position: [0.8426717204246683, -0.03645773851366192, 0.9877955895219563]
          orientation: [0, 0, 0.02138363978495533, 0.9997713438329523]
    - primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [0.4430375284650305, -0.05356073874073757, 0.4377955895219564]
          orientation: [0, 0, 0.02138363978495533, 0.9997713438329523]
      id: side_frontA
    - primitive_poses:
        - orientation: [0, 0, 0.02138363978495533, 0.9997713438329523]
          position: [0.4430375284650305, -0.05356073874073757, 0.7377955895219563]
      id: side_frontB
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - id: side_left
      primitive_poses:
        - orientation: [0, 0, 0.02138363978495533, 0.9997713438329523]
          position: [0.8076825716284048, -0.3882755315067294, 0.6377955895219565]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
    - primitive_poses:
        - orientation: [0, 0, 0.02138363978495533, 0.9997713438329523]
          position: [0.7777523212310224, 0.3110843044226367, 0.6377955895219565]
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