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
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - primitive_poses:
        - position: [0.6946156907923782, 0.2865603581261482, 0.2857153891765047]
          orientation: [0, 0, 0.131342179392413, 0.9913370929771825]
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      id: Cube1
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.131342179392413, 0.9913370929771825]
          position: [0.6946156907923782, 0.2865603581261482, 0.2057153891765048]
      id: base
    - primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      id: side_back
      primitive_poses:
        - orientation: [0, 0, 0.131342179392413, 0.9913370929771825]
          position: [1.032540153131094, 0.3777034201390618, 0.5657153891765049]
    - primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.131342179392413, 0.9913370929771825]
          position: [0.7428906139836231, 0.2995807955565644, 0.9157153891765047]
      id: side_cap
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      id: side_frontA
      primitive_poses:
        - orientation: [0, 0, 0.131342179392413, 0.9913370929771825]
          position: [0.3566912284536622, 0.1954172961132345, 0.3657153891765047]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      id: side_frontB
      primitive_poses:
        - position: [0.3566912284536622, 0.1954172961132345, 0.6657153891765047]
          orientation: [0, 0, 0.131342179392413, 0.9913370929771825]
    - id: side_left
      primitive_poses:
        - orientation: [0, 0, 0.131342179392413, 0.9913370929771825]
          position: [0.7857587528052918, -0.05136410421256765, 0.5657153891765049]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
    - primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - position: [0.6034726287794645, 0.624484820464864, 0.5657153891765049]
          orientation: [0, 0, 0.131342179392413, 0.9913370929771825]
      id: side_right
robot_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
name: ""
robot_model_name: panda