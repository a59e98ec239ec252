fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
name: ""
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
      primitive_poses:
        - orientation: [0, 0, -0.02068120657921376, 0.9997861209750953]
          position: [0.8369145491256933, -0.1103377366192478, 0.313072000793743]
      id: Cube1
    - id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.02068120657921376, 0.9997861209750953]
          position: [0.8369145491256933, -0.1103377366192478, 0.2330720007937429]
    - primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      id: side_back
      primitive_poses:
        - orientation: [0, 0, -0.02068120657921376, 0.9997861209750953]
          position: [1.186615150511793, -0.1248114849312895, 0.593072000793743]
    - primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
      primitive_poses:
        - position: [0.886871777895136, -0.1124054149495395, 0.9430720007937429]
          orientation: [0, 0, -0.02068120657921376, 0.9997861209750953]
      id: side_cap
    - primitive_poses:
        - orientation: [0, 0, -0.02068120657921376, 0.9997861209750953]
          position: [0.4872139477395938, -0.0958639883072061, 0.3930720007937429]
      id: side_frontA
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
    - primitive_poses:
        - position: [0.4872139477395938, -0.0958639883072061, 0.6930720007937429]
          orientation: [0, 0, -0.02068120657921376, 0.9997861209750953]
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      id: side_frontB
    - primitive_poses:
        - orientation: [0, 0, -0.02068120657921376, 0.9997861209750953]
          position: [0.8224408008136517, -0.4600383380053474, 0.593072000793743]
      id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_right
      primitive_poses:
        - orientation: [0, 0, -0.02068120657921376, 0.9997861209750953]
          position: [0.8513882974377351, 0.2393628647668517, 0.593072000793743]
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