world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.1213440458419243, 0.9926105089805936]
          position: [0.75559861061933, 0.1149682146396017, 0.4165668882454177]
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
      id: Cube1
    - primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [0.75559861061933, 0.1149682146396017, 0.3365668882454177]
          orientation: [0, 0, 0.1213440458419243, 0.9926105089805936]
      id: base
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      id: side_back
      primitive_poses:
        - position: [1.095291546396429, 0.1992813772130436, 0.6965668882454178]
          orientation: [0, 0, 0.1213440458419243, 0.9926105089805936]
    - id: side_cap
      primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
      primitive_poses:
        - position: [0.8041261728732012, 0.1270129521500934, 1.046566888245418]
          orientation: [0, 0, 0.1213440458419243, 0.9926105089805936]
    - primitive_poses:
        - orientation: [0, 0, 0.1213440458419243, 0.9926105089805936]
          position: [0.4159056748422308, 0.03065505206615982, 0.4965668882454176]
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      id: side_frontA
    - id: side_frontB
      primitive_poses:
        - orientation: [0, 0, 0.1213440458419243, 0.9926105089805936]
          position: [0.4159056748422308, 0.03065505206615982, 0.7965668882454177]
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
    - id: side_left
      primitive_poses:
        - orientation: [0, 0, 0.1213440458419243, 0.9926105089805936]
          position: [0.8399117731927719, -0.2247247211374974, 0.6965668882454178]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
    - primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_right
      primitive_poses:
        - position: [0.6712854480458881, 0.4546611504167009, 0.6965668882454178]
          orientation: [0, 0, 0.1213440458419243, 0.9926105089805936]
name: ""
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
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]