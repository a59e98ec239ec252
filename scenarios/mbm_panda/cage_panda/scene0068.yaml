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
name: ""
world:
  collision_objects:
    - id: Cube1
      primitive_poses:
        - position: [0.8438402369921083, 0.03692609609484637, 0.331174770697533]
          orientation: [0, 0, 0.08191461282760293, 0.996639351122212]
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
    - primitive_poses:
        - orientation: [0, 0, 0.08191461282760293, 0.996639351122212]
          position: [0.8438402369921083, 0.03692609609484637, 0.2511747706975329]
      id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - id: side_back
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.08191461282760293, 0.996639351122212]
          position: [1.189143234335821, 0.09407362469799693, 0.611174770697533]
    - primitive_poses:
        - position: [0.8931692366126387, 0.04509002875243928, 0.9611747706975329]
          orientation: [0, 0, 0.08191461282760293, 0.996639351122212]
      id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
    - primitive_poses:
        - position: [0.4985372396483956, -0.02022143250830423, 0.4111747706975329]
          orientation: [0, 0, 0.08191461282760293, 0.996639351122212]
      id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.08191461282760293, 0.996639351122212]
          position: [0.4985372396483956, -0.02022143250830423, 0.7111747706975329]
      id: side_frontB
    - id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.08191461282760293, 0.996639351122212]
          position: [0.9009877655952589, -0.3083769012488664, 0.611174770697533]
    - primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.08191461282760293, 0.996639351122212]
          position: [0.7866927083889577, 0.3822290934385592, 0.611174770697533]
      id: side_right
robot_model_name: panda
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]