fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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
robot_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - primitive_poses:
        - position: [0.7868908604671212, 0.1243765499164958, 0.356342533675942]
          orientation: [0, 0, 0.01727986157336253, 0.9998506920455701]
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      id: Cube1
    - id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.01727986157336253, 0.9998506920455701]
          position: [0.7868908604671212, 0.1243765499164958, 0.276342533675942]
    - primitive_poses:
        - position: [1.136681844935925, 0.1364706470033005, 0.6363425336759421]
          orientation: [0, 0, 0.01727986157336253, 0.9998506920455701]
      id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      primitive_poses:
        - position: [0.8368610011055216, 0.1261042780717536, 0.9863425336759419]
          orientation: [0, 0, 0.01727986157336253, 0.9998506920455701]
    - primitive_poses:
        - orientation: [0, 0, 0.01727986157336253, 0.9998506920455701]
          position: [0.4370998759983173, 0.1122824528296911, 0.436342533675942]
      id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.01727986157336253, 0.9998506920455701]
          position: [0.4370998759983173, 0.1122824528296911, 0.7363425336759419]
      id: side_frontB
    - primitive_poses:
        - position: [0.798984957553926, -0.225414434552308, 0.6363425336759421]
          orientation: [0, 0, 0.01727986157336253, 0.9998506920455701]
      id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
    - primitive_poses:
        - position: [0.7747967633803164, 0.4741675343852996, 0.6363425336759421]
          orientation: [0, 0, 0.01727986157336253, 0.9998506920455701]
      id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
name: ""
robot_model_name: panda