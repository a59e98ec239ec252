fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_model_name: panda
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
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.01361125349214737, 0.9999073625983421]
          position: [0.7818261185462174, -0.105411959585419, 0.3753859011120129]
      id: Cube1
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
    - id: base
      primitive_poses:
        - orientation: [0, 0, -0.01361125349214737, 0.9999073625983421]
          position: [0.7818261185462174, -0.105411959585419, 0.2953859011120129]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - primitive_poses:
        - position: [1.131696432191078, -0.1149389543921124, 0.655385901112013]
          orientation: [0, 0, -0.01361125349214737, 0.9999073625983421]
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      id: side_back
    - id: side_cap
      primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.01361125349214737, 0.9999073625983421]
          position: [0.8318075919240546, -0.1067729588435181, 1.005385901112013]
    - id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - position: [0.4319558049013566, -0.09588496477872561, 0.4553859011120129]
          orientation: [0, 0, -0.01361125349214737, 0.9999073625983421]
    - id: side_frontB
      primitive_poses:
        - orientation: [0, 0, -0.01361125349214737, 0.9999073625983421]
          position: [0.4319558049013566, -0.09588496477872561, 0.7553859011120129]
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
    - primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.01361125349214737, 0.9999073625983421]
          position: [0.772299123739524, -0.4552822732302797, 0.655385901112013]
      id: side_left
    - primitive_poses:
        - orientation: [0, 0, -0.01361125349214737, 0.9999073625983421]
          position: [0.7913531133529108, 0.2444583540594417, 0.655385901112013]
      id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
name: ""