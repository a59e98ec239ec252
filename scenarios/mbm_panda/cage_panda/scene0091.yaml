robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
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
name: ""
world:
  collision_objects:
    - id: Cube1
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.006782619430423291, 0.9999769977722798]
          position: [0.8464616642696625, -0.07207966742139266, 0.2692750705746216]
    - primitive_poses:
        - position: [0.8464616642696625, -0.07207966742139266, 0.1892750705746216]
          orientation: [0, 0, 0.006782619430423291, 0.9999769977722798]
      id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - primitive_poses:
        - position: [1.196429461521226, -0.06733194303084603, 0.5492750705746217]
          orientation: [0, 0, 0.006782619430423291, 0.9999769977722798]
      id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      primitive_poses:
        - position: [0.8964570638770286, -0.07140142107988599, 0.8992750705746215]
          orientation: [0, 0, 0.006782619430423291, 0.9999769977722798]
      id: side_cap
    - primitive_poses:
        - orientation: [0, 0, 0.006782619430423291, 0.9999769977722798]
          position: [0.4964938670180991, -0.07682739181193929, 0.3492750705746216]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      id: side_frontA
    - primitive_poses:
        - orientation: [0, 0, 0.006782619430423291, 0.9999769977722798]
          position: [0.4964938670180991, -0.07682739181193929, 0.6492750705746215]
      id: side_frontB
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_left
      primitive_poses:
        - position: [0.8512093886602092, -0.4220474646729561, 0.5492750705746217]
          orientation: [0, 0, 0.006782619430423291, 0.9999769977722798]
    - id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.006782619430423291, 0.9999769977722798]
          position: [0.841713939879116, 0.2778881298301707, 0.5492750705746217]