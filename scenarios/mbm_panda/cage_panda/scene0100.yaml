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
world:
  collision_objects:
    - primitive_poses:
        - position: [0.765484512417772, 0.007979963488479506, 0.3992319639955735]
          orientation: [0, 0, 0.04403129664896367, 0.9990301521552846]
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      id: Cube1
    - primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: base
      primitive_poses:
        - position: [0.765484512417772, 0.007979963488479506, 0.3192319639955735]
          orientation: [0, 0, 0.04403129664896367, 0.9990301521552846]
    - primitive_poses:
        - orientation: [0, 0, 0.04403129664896367, 0.9990301521552846]
          position: [1.114127383858559, 0.03877197858204556, 0.6792319639955736]
      id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - primitive_poses:
        - orientation: [0, 0, 0.04403129664896367, 0.9990301521552846]
          position: [0.8152906369093131, 0.01237882278756037, 1.029231963995573]
      id: side_cap
      primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
    - id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.04403129664896367, 0.9990301521552846]
          position: [0.4168416409769843, -0.02281205160508654, 0.4792319639955734]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - position: [0.4168416409769843, -0.02281205160508654, 0.7792319639955735]
          orientation: [0, 0, 0.04403129664896367, 0.9990301521552846]
      id: side_frontB
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [0.7962765275113382, -0.3406629079523081, 0.6792319639955736]
          orientation: [0, 0, 0.04403129664896367, 0.9990301521552846]
      id: side_left
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_right
      primitive_poses:
        - orientation: [0, 0, 0.04403129664896367, 0.9990301521552846]
          position: [0.7346924973242059, 0.3566228349292672, 0.6792319639955736]
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []