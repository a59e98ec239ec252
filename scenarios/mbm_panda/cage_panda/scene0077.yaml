fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
name: ""
world:
  collision_objects:
    - primitive_poses:
        - position: [0.8397917057165651, -0.01458728342199453, 0.2746352886740761]
          orientation: [0, 0, 0.04241418631339935, 0.9991001135018314]
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      id: Cube1
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.04241418631339935, 0.9991001135018314]
          position: [0.8397917057165651, -0.01458728342199453, 0.1946352886740761]
      id: base
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      primitive_poses:
        - position: [1.188532431476126, 0.01507592942986904, 0.5546352886740762]
          orientation: [0, 0, 0.04241418631339935, 0.9991001135018314]
      id: side_back
    - primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
      id: side_cap
      primitive_poses:
        - orientation: [0, 0, 0.04241418631339935, 0.9991001135018314]
          position: [0.8896118093965023, -0.01034968158601401, 0.9046352886740761]
    - primitive_poses:
        - position: [0.4910509799570046, -0.0442504962738581, 0.3546352886740761]
          orientation: [0, 0, 0.04241418631339935, 0.9991001135018314]
      id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - id: side_frontB
      primitive_poses:
        - position: [0.4910509799570046, -0.0442504962738581, 0.6546352886740761]
          orientation: [0, 0, 0.04241418631339935, 0.9991001135018314]
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
    - primitive_poses:
        - position: [0.8694549185684287, -0.3633280091815551, 0.5546352886740762]
          orientation: [0, 0, 0.04241418631339935, 0.9991001135018314]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_left
    - primitive_poses:
        - position: [0.8101284928647016, 0.3341534423375661, 0.5546352886740762]
          orientation: [0, 0, 0.04241418631339935, 0.9991001135018314]
      id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
robot_model_name: panda