name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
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
    - primitive_poses:
        - position: [0.8139886446212564, -0.06201204969015574, 0.2636973244997712]
          orientation: [0, 0, 0.02114542248663177, 0.9997764105578116]
      id: Cube1
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
    - id: base
      primitive_poses:
        - orientation: [0, 0, 0.02114542248663177, 0.9997764105578116]
          position: [0.8139886446212564, -0.06201204969015574, 0.1836973244997712]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      id: side_back
      primitive_poses:
        - orientation: [0, 0, 0.02114542248663177, 0.9997764105578116]
          position: [1.16367565439676, -0.04721356347476655, 0.5436973244997713]
    - primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      primitive_poses:
        - position: [0.8639439317320425, -0.05989798023081443, 0.8936973244997711]
          orientation: [0, 0, 0.02114542248663177, 0.9997764105578116]
      id: side_cap
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      id: side_frontA
      primitive_poses:
        - position: [0.4643016348457532, -0.07681053590554496, 0.3436973244997712]
          orientation: [0, 0, 0.02114542248663177, 0.9997764105578116]
    - id: side_frontB
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.02114542248663177, 0.9997764105578116]
          position: [0.4643016348457532, -0.07681053590554496, 0.6436973244997711]
    - id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [0.8287871308366456, -0.411699059465659, 0.5436973244997713]
          orientation: [0, 0, 0.02114542248663177, 0.9997764105578116]
    - primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_right
      primitive_poses:
        - position: [0.7991901584058673, 0.2876749600853475, 0.5436973244997713]
          orientation: [0, 0, 0.02114542248663177, 0.9997764105578116]