robot_model_name: panda
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.0246074572697727, 0.999697190676615]
          position: [0.8383507144872201, -0.03241278425851137, 0.355060821711541]
      id: Cube1
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
    - primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.0246074572697727, 0.999697190676615]
          position: [0.8383507144872201, -0.03241278425851137, 0.2750608217115409]
      id: base
    - primitive_poses:
        - orientation: [0, 0, 0.0246074572697727, 0.999697190676615]
          position: [1.187926845619921, -0.01519278012691074, 0.635060821711541]
      id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - primitive_poses:
        - position: [0.8882901617918917, -0.02995278366828271, 0.9850608217115409]
          orientation: [0, 0, 0.0246074572697727, 0.999697190676615]
      id: side_cap
      primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
    - id: side_frontA
      primitive_poses:
        - position: [0.4887745833545186, -0.04963278839011201, 0.4350608217115409]
          orientation: [0, 0, 0.0246074572697727, 0.999697190676615]
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
    - primitive_poses:
        - position: [0.4887745833545186, -0.04963278839011201, 0.7350608217115409]
          orientation: [0, 0, 0.0246074572697727, 0.999697190676615]
      id: side_frontB
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.0246074572697727, 0.999697190676615]
          position: [0.8555707186188207, -0.3819889153912128, 0.635060821711541]
      id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
    - primitive_poses:
        - orientation: [0, 0, 0.0246074572697727, 0.999697190676615]
          position: [0.8211307103556195, 0.31716334687419, 0.635060821711541]
      id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
robot_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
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