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
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_model_name: panda
world:
  collision_objects:
    - id: Cube1
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      primitive_poses:
        - position: [0.8602009910226941, 0.07474154363184435, 0.2773637196701423]
          orientation: [0, 0, 0.084463396529547, 0.9964265826676306]
    - id: base
      primitive_poses:
        - orientation: [0, 0, 0.084463396529547, 0.9964265826676306]
          position: [0.8602009910226941, 0.07474154363184435, 0.1973637196701423]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.084463396529547, 0.9964265826676306]
          position: [1.205207145275379, 0.1336546451269506, 0.5573637196701424]
    - id: side_cap
      primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
      primitive_poses:
        - position: [0.9094875844873633, 0.08315770098828809, 0.9073637196701423]
          orientation: [0, 0, 0.084463396529547, 0.9964265826676306]
    - primitive_poses:
        - position: [0.5151948367700093, 0.01582844213673806, 0.3573637196701422]
          orientation: [0, 0, 0.084463396529547, 0.9964265826676306]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      id: side_frontA
    - primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [0.5151948367700093, 0.01582844213673806, 0.6573637196701423]
          orientation: [0, 0, 0.084463396529547, 0.9964265826676306]
      id: side_frontB
    - primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.084463396529547, 0.9964265826676306]
          position: [0.9191140925178004, -0.2702646106208404, 0.5573637196701424]
      id: side_left
    - id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [0.8012878895275878, 0.419747697884529, 0.5573637196701424]
          orientation: [0, 0, 0.084463396529547, 0.9964265826676306]