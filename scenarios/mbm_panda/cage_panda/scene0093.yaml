name: ""
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.04834417873588265, 0.9988307366027305]
          position: [0.7760083083122659, -0.009314710662028075, 0.2422697531412631]
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
      id: Cube1
    - primitive_poses:
        - orientation: [0, 0, 0.04834417873588265, 0.9988307366027305]
          position: [0.7760083083122659, -0.009314710662028075, 0.1622697531412631]
      id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - id: side_back
      primitive_poses:
        - position: [1.124372296579913, 0.02448664549802292, 0.5222697531412632]
          orientation: [0, 0, 0.04834417873588265, 0.9988307366027305]
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
    - primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
      primitive_poses:
        - position: [0.8257745923505011, -0.004485945496306515, 0.8722697531412631]
          orientation: [0, 0, 0.04834417873588265, 0.9988307366027305]
      id: side_cap
    - primitive_poses:
        - orientation: [0, 0, 0.04834417873588265, 0.9988307366027305]
          position: [0.4276443200446187, -0.0431160668220791, 0.3222697531412631]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      id: side_frontA
    - primitive_poses:
        - orientation: [0, 0, 0.04834417873588265, 0.9988307366027305]
          position: [0.4276443200446187, -0.0431160668220791, 0.6222697531412631]
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      id: side_frontB
    - id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.04834417873588265, 0.9988307366027305]
          position: [0.8098096644723168, -0.3576786989296752, 0.5222697531412632]
    - primitive_poses:
        - orientation: [0, 0, 0.04834417873588265, 0.9988307366027305]
          position: [0.7422069521522149, 0.339049277605619, 0.5222697531412632]
      id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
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