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
    - primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
      id: Cube1
      primitive_poses:
        - orientation: [0, 0, 0.04444583919524547, 0.9990117954149643]
          position: [0.756285880407463, 0.1550595275091652, 0.3361723048557869]
    - id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - position: [0.756285880407463, 0.1550595275091652, 0.2561723048557869]
          orientation: [0, 0, 0.04444583919524547, 0.9990117954149643]
    - id: side_back
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      primitive_poses:
        - position: [1.104903077572224, 0.1861408698383821, 0.616172304855787]
          orientation: [0, 0, 0.04444583919524547, 0.9990117954149643]
    - primitive_poses:
        - orientation: [0, 0, 0.04444583919524547, 0.9990117954149643]
          position: [0.8060883371452859, 0.1594997192704819, 0.9661723048557869]
      id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.04444583919524547, 0.9990117954149643]
          position: [0.4076686832427017, 0.1239781851799483, 0.4161723048557868]
      id: side_frontA
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
    - id: side_frontB
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [0.4076686832427017, 0.1239781851799483, 0.7161723048557869]
          orientation: [0, 0, 0.04444583919524547, 0.9990117954149643]
    - id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.04444583919524547, 0.9990117954149643]
          position: [0.7873672227366799, -0.193557669655596, 0.616172304855787]
    - id: side_right
      primitive_poses:
        - orientation: [0, 0, 0.04444583919524547, 0.9990117954149643]
          position: [0.7252045380782461, 0.5036767246739264, 0.616172304855787]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_model_name: panda
name: ""
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []