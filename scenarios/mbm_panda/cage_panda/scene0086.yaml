robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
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
name: ""
world:
  collision_objects:
    - id: Cube1
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
      primitive_poses:
        - position: [0.7225555447056113, -0.1819864602835879, 0.3774560442984453]
          orientation: [0, 0, -0.09487240615094403, 0.9954894407029792]
    - id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.09487240615094403, 0.9954894407029792]
          position: [0.7225555447056113, -0.1819864602835879, 0.2974560442984453]
    - id: side_back
      primitive_poses:
        - position: [1.066255003291402, -0.2480975952597322, 0.6574560442984454]
          orientation: [0, 0, -0.09487240615094403, 0.9954894407029792]
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
    - primitive_poses:
        - position: [0.7716554673607241, -0.1914309081373228, 1.007456044298445]
          orientation: [0, 0, -0.09487240615094403, 0.9954894407029792]
      id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
    - primitive_poses:
        - orientation: [0, 0, -0.09487240615094403, 0.9954894407029792]
          position: [0.37885608611982, -0.1158753253074435, 0.4574560442984452]
      id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      id: side_frontB
      primitive_poses:
        - orientation: [0, 0, -0.09487240615094403, 0.9954894407029792]
          position: [0.37885608611982, -0.1158753253074435, 0.7574560442984453]
    - id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - position: [0.6564444097294668, -0.5256859188693791, 0.6574560442984454]
          orientation: [0, 0, -0.09487240615094403, 0.9954894407029792]
    - primitive_poses:
        - position: [0.7886666796817556, 0.1617129983022033, 0.6574560442984454]
          orientation: [0, 0, -0.09487240615094403, 0.9954894407029792]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_right
robot_model_name: panda