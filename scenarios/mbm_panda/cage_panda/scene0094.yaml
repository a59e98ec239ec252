robot_model_name: panda
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.006312377504898446, 0.9999800767466498]
          position: [0.8092164879575764, 0.08919249727735008, 0.3514504870381408]
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
      id: Cube1
    - id: base
      primitive_poses:
        - position: [0.8092164879575764, 0.08919249727735008, 0.2714504870381408]
          orientation: [0, 0, -0.006312377504898446, 0.9999800767466498]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.006312377504898446, 0.9999800767466498]
          position: [1.159188595680741, 0.08477392105808856, 0.6314504870381409]
    - id: side_cap
      primitive_poses:
        - orientation: [0, 0, -0.006312377504898446, 0.9999800767466498]
          position: [0.8592125033465998, 0.08856127210316986, 0.9814504870381408]
      primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
    - primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      id: side_frontA
      primitive_poses:
        - position: [0.4592443802344114, 0.0936110734966116, 0.4314504870381408]
          orientation: [0, 0, -0.006312377504898446, 0.9999800767466498]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - position: [0.4592443802344114, 0.0936110734966116, 0.7314504870381408]
          orientation: [0, 0, -0.006312377504898446, 0.9999800767466498]
      id: side_frontB
    - id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.006312377504898446, 0.9999800767466498]
          position: [0.8047979117383148, -0.2607796104458148, 0.6314504870381409]
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.006312377504898446, 0.9999800767466498]
          position: [0.813635064176838, 0.439164605000515, 0.6314504870381409]
      id: side_right
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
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
name: ""