world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.1241177695693453, 0.9922674938125964]
          position: [0.7204113242036501, -0.2523799039597064, 0.377096766837573]
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
      id: Cube1
    - primitive_poses:
        - orientation: [0, 0, -0.1241177695693453, 0.9922674938125964]
          position: [0.7204113242036501, -0.2523799039597064, 0.297096766837573]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: base
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      id: side_back
      primitive_poses:
        - position: [1.059627669697642, -0.338590523663435, 0.6570967668375731]
          orientation: [0, 0, -0.1241177695693453, 0.9922674938125964]
    - primitive_poses:
        - orientation: [0, 0, -0.1241177695693453, 0.9922674938125964]
          position: [0.7688708021313631, -0.2646957067745248, 1.007096766837573]
      id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
    - primitive_poses:
        - orientation: [0, 0, -0.1241177695693453, 0.9922674938125964]
          position: [0.3811949787096584, -0.1661692842559779, 0.457096766837573]
      id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - primitive_poses:
        - position: [0.3811949787096584, -0.1661692842559779, 0.757096766837573]
          orientation: [0, 0, -0.1241177695693453, 0.9922674938125964]
      id: side_frontB
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_left
      primitive_poses:
        - position: [0.6342007044999215, -0.591596249453698, 0.6570967668375731]
          orientation: [0, 0, -0.1241177695693453, 0.9922674938125964]
    - primitive_poses:
        - orientation: [0, 0, -0.1241177695693453, 0.9922674938125964]
          position: [0.8066219439073786, 0.08683644153428516, 0.6570967668375731]
      id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]