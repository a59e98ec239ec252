world:
  collision_objects:
    - primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      id: Cube1
      primitive_poses:
        - position: [0.7285854221036697, -0.2691538492021316, 0.3089814460703786]
          orientation: [0, 0, -0.119081856211744, 0.9928844401646979]
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      id: base
      primitive_poses:
        - orientation: [0, 0, -0.119081856211744, 0.9928844401646979]
          position: [0.7285854221036697, -0.2691538492021316, 0.2289814460703786]
    - id: side_back
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      primitive_poses:
        - position: [1.068659080168485, -0.3519180146991309, 0.5889814460703786]
          orientation: [0, 0, -0.119081856211744, 0.9928844401646979]
    - primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
      id: side_cap
      primitive_poses:
        - orientation: [0, 0, -0.119081856211744, 0.9928844401646979]
          position: [0.7771673732557862, -0.2809773014159886, 0.9389814460703785]
    - primitive_poses:
        - orientation: [0, 0, -0.119081856211744, 0.9928844401646979]
          position: [0.3885117640388538, -0.1863896837051322, 0.3889814460703785]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      id: side_frontA
    - id: side_frontB
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.119081856211744, 0.9928844401646979]
          position: [0.3885117640388538, -0.1863896837051322, 0.6889814460703785]
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_left
      primitive_poses:
        - orientation: [0, 0, -0.119081856211744, 0.9928844401646979]
          position: [0.6458212566066704, -0.6092275072669474, 0.5889814460703786]
    - id: side_right
      primitive_poses:
        - orientation: [0, 0, -0.119081856211744, 0.9928844401646979]
          position: [0.811349587600669, 0.07091980886268431, 0.5889814460703786]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
robot_model_name: panda
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
name: ""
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