robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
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
    - primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      id: Cube1
      primitive_poses:
        - position: [0.8623312842396385, -0.1928214548865519, 0.2966858632590376]
          orientation: [0, 0, -0.06502870835268788, 0.9978833935335235]
    - id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.06502870835268788, 0.9978833935335235]
          position: [0.8623312842396385, -0.1928214548865519, 0.2166858632590375]
    - id: side_back
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      primitive_poses:
        - position: [1.209371171202625, -0.2382452026042092, 0.5766858632590377]
          orientation: [0, 0, -0.06502870835268788, 0.9978833935335235]
    - primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      id: side_cap
      primitive_poses:
        - position: [0.9119084109486364, -0.1993105617033601, 0.9266858632590376]
          orientation: [0, 0, -0.06502870835268788, 0.9978833935335235]
    - id: side_frontA
      primitive_poses:
        - position: [0.5152913972766516, -0.1473977071688945, 0.3766858632590375]
          orientation: [0, 0, -0.06502870835268788, 0.9978833935335235]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - id: side_frontB
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.06502870835268788, 0.9978833935335235]
          position: [0.5152913972766516, -0.1473977071688945, 0.6766858632590376]
    - primitive_poses:
        - position: [0.8169075365219811, -0.5398613418495386, 0.5766858632590377]
          orientation: [0, 0, -0.06502870835268788, 0.9978833935335235]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_left
    - id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [0.9077550319572958, 0.1542184320764348, 0.5766858632590377]
          orientation: [0, 0, -0.06502870835268788, 0.9978833935335235]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]