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
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
world:
  collision_objects:
    - primitive_poses:
        - position: [0.7397961931123658, -0.2244515602226439, 0.2972408148515699]
          orientation: [0, 0, -0.09975410966345244, 0.995012119325816]
      id: Cube1
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
    - primitive_poses:
        - position: [0.7397961931123658, -0.2244515602226439, 0.2172408148515699]
          orientation: [0, 0, -0.09975410966345244, 0.995012119325816]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: base
    - id: side_back
      primitive_poses:
        - orientation: [0, 0, -0.09975410966345244, 0.995012119325816]
          position: [1.082830575436042, -0.2939311438700281, 0.57724081485157]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - primitive_poses:
        - position: [0.7888011048728909, -0.2343772150294131, 0.9272408148515698]
          orientation: [0, 0, -0.09975410966345244, 0.995012119325816]
      primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
      id: side_cap
    - id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - position: [0.3967618107886894, -0.1549719765752597, 0.3772408148515699]
          orientation: [0, 0, -0.09975410966345244, 0.995012119325816]
    - primitive_poses:
        - position: [0.3967618107886894, -0.1549719765752597, 0.6772408148515698]
          orientation: [0, 0, -0.09975410966345244, 0.995012119325816]
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      id: side_frontB
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.09975410966345244, 0.995012119325816]
          position: [0.6703166094649816, -0.5674859425463202, 0.57724081485157]
      id: side_left
    - primitive_poses:
        - position: [0.8092757767597499, 0.1185828221010324, 0.57724081485157]
          orientation: [0, 0, -0.09975410966345244, 0.995012119325816]
      id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world