world:
  collision_objects:
    - primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
      primitive_poses:
        - orientation: [0, 0, 0.1756334233323865, 0.9844556366888996]
          position: [0.7916828426489173, 0.1879876504885361, 0.295025653766885]
      id: Cube1
    - primitive_poses:
        - position: [0.7916828426489173, 0.1879876504885361, 0.215025653766885]
          orientation: [0, 0, 0.1756334233323865, 0.9844556366888996]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: base
    - id: side_back
      primitive_poses:
        - position: [1.1200898730749, 0.3090199700019109, 0.5750256537668851]
          orientation: [0, 0, 0.1756334233323865, 0.9844556366888996]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.1756334233323865, 0.9844556366888996]
          position: [0.8385981327097719, 0.2052779818475896, 0.9250256537668849]
      id: side_cap
    - id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.1756334233323865, 0.9844556366888996]
          position: [0.4632758122229346, 0.06695533097516113, 0.375025653766885]
    - primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.1756334233323865, 0.9844556366888996]
          position: [0.4632758122229346, 0.06695533097516113, 0.6750256537668849]
      id: side_frontB
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_left
      primitive_poses:
        - position: [0.9127151621622922, -0.1404193799374466, 0.5750256537668851]
          orientation: [0, 0, 0.1756334233323865, 0.9844556366888996]
    - id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.1756334233323865, 0.9844556366888996]
          position: [0.6706505231355424, 0.5163946809145187, 0.5750256537668851]
name: ""
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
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