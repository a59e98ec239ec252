fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
name: ""
robot_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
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
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      primitive_poses:
        - position: [0.8658510708664464, 0.07564211582509626, 0.2534229031392378]
          orientation: [0, 0, 0.001577030624211116, 0.999998756486432]
      id: Cube1
    - primitive_poses:
        - orientation: [0, 0, 0.001577030624211116, 0.999998756486432]
          position: [0.8658510708664464, 0.07564211582509626, 0.1734229031392378]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: base
    - primitive_poses:
        - position: [1.215849329948533, 0.07674603588930276, 0.5334229031392379]
          orientation: [0, 0, 0.001577030624211116, 0.999998756486432]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      id: side_back
    - primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      id: side_cap
      primitive_poses:
        - position: [0.9158508221638874, 0.07579981869141147, 0.8834229031392378]
          orientation: [0, 0, 0.001577030624211116, 0.999998756486432]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.001577030624211116, 0.999998756486432]
          position: [0.5158528117843592, 0.07453819576088977, 0.3334229031392378]
      id: side_frontA
    - primitive_poses:
        - orientation: [0, 0, 0.001577030624211116, 0.999998756486432]
          position: [0.5158528117843592, 0.07453819576088977, 0.6334229031392378]
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      id: side_frontB
    - primitive_poses:
        - position: [0.8669549909306529, -0.274356143256991, 0.5334229031392379]
          orientation: [0, 0, 0.001577030624211116, 0.999998756486432]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_left
    - id: side_right
      primitive_poses:
        - position: [0.86474715080224, 0.4256403749071834, 0.5334229031392379]
          orientation: [0, 0, 0.001577030624211116, 0.999998756486432]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box