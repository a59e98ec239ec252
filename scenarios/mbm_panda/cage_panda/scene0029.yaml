name: ""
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
world:
  collision_objects:
    - id: Cube1
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
      primitive_poses:
        - orientation: [0, 0, 0.04824785706881525, 0.998835393990555]
          position: [0.8142486437698644, -0.0107454647452621, 0.2900216295738061]
    - primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: base
      primitive_poses:
        - position: [0.8142486437698644, -0.0107454647452621, 0.2100216295738061]
          orientation: [0, 0, 0.04824785706881525, 0.998835393990555]
    - primitive_poses:
        - position: [1.162619144771651, 0.02298870238190893, 0.5700216295738062]
          orientation: [0, 0, 0.04824785706881525, 0.998835393990555]
      id: side_back
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
    - primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
      id: side_cap
      primitive_poses:
        - orientation: [0, 0, 0.04824785706881525, 0.998835393990555]
          position: [0.864015858198691, -0.005926298012809098, 0.9200216295738061]
    - id: side_frontA
      primitive_poses:
        - position: [0.4658781427680774, -0.04447963187243315, 0.3700216295738061]
          orientation: [0, 0, 0.04824785706881525, 0.998835393990555]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.04824785706881525, 0.998835393990555]
          position: [0.4658781427680774, -0.04447963187243315, 0.6700216295738061]
      id: side_frontB
    - primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.04824785706881525, 0.998835393990555]
          position: [0.8479828108970354, -0.3591159657470491, 0.5700216295738062]
      id: side_left
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_right
      primitive_poses:
        - orientation: [0, 0, 0.04824785706881525, 0.998835393990555]
          position: [0.7805144766426934, 0.337625036256525, 0.5700216295738062]
robot_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_model_name: panda