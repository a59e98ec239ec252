robot_model_name: panda
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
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
    - primitive_poses:
        - position: [0.8049800483544459, -0.1151165568415084, 0.3088840633329747]
          orientation: [0, 0, -0.0162771052588536, 0.9998675191466079]
      id: Cube1
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
    - id: base
      primitive_poses:
        - position: [0.8049800483544459, -0.1151165568415084, 0.2288840633329747]
          orientation: [0, 0, -0.0162771052588536, 0.9998675191466079]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.0162771052588536, 0.9998675191466079]
          position: [1.154794587445521, -0.1265090210393491, 0.5888840633329748]
      id: side_back
    - primitive_poses:
        - orientation: [0, 0, -0.0162771052588536, 0.9998675191466079]
          position: [0.8549535539388852, -0.1167440517269142, 0.9388840633329747]
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      id: side_cap
    - primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      id: side_frontA
      primitive_poses:
        - position: [0.4551655092633714, -0.1037240926436677, 0.3888840633329746]
          orientation: [0, 0, -0.0162771052588536, 0.9998675191466079]
    - id: side_frontB
      primitive_poses:
        - position: [0.4551655092633714, -0.1037240926436677, 0.6888840633329747]
          orientation: [0, 0, -0.0162771052588536, 0.9998675191466079]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - primitive_poses:
        - orientation: [0, 0, -0.0162771052588536, 0.9998675191466079]
          position: [0.7935875841566052, -0.4649310959325829, 0.5888840633329748]
      id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
    - primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_right
      primitive_poses:
        - orientation: [0, 0, -0.0162771052588536, 0.9998675191466079]
          position: [0.8163725125522866, 0.2346979822495661, 0.5888840633329748]