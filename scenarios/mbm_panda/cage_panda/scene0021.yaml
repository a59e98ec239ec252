robot_model_name: panda
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
name: ""
robot_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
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
world:
  collision_objects:
    - primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      primitive_poses:
        - position: [0.8728718672586777, 0.01407516550100288, 0.3164086928498624]
          orientation: [0, 0, 0.06199797187337527, 0.9980762753835942]
      id: Cube1
    - primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [0.8728718672586777, 0.01407516550100288, 0.2364086928498624]
          orientation: [0, 0, 0.06199797187337527, 0.9980762753835942]
      id: base
    - primitive_poses:
        - orientation: [0, 0, 0.06199797187337527, 0.9980762753835942]
          position: [1.220181243297189, 0.05739025889510352, 0.5964086928498625]
      id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - id: side_cap
      primitive_poses:
        - position: [0.9224874924070364, 0.02026303598587439, 0.9464086928498624]
          orientation: [0, 0, 0.06199797187337527, 0.9980762753835942]
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.06199797187337527, 0.9980762753835942]
          position: [0.525562491220166, -0.02923992789309778, 0.3964086928498624]
      id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      id: side_frontB
      primitive_poses:
        - position: [0.525562491220166, -0.02923992789309778, 0.6964086928498624]
          orientation: [0, 0, 0.06199797187337527, 0.9980762753835942]
    - id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [0.9161869606527784, -0.3332342105375088, 0.5964086928498625]
          orientation: [0, 0, 0.06199797187337527, 0.9980762753835942]
    - id: side_right
      primitive_poses:
        - orientation: [0, 0, 0.06199797187337527, 0.9980762753835942]
          position: [0.829556773864577, 0.3613845415395146, 0.5964086928498625]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]