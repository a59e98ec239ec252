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
world:
  collision_objects:
    - primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      primitive_poses:
        - position: [0.7709715346945548, -0.2410477445245954, 0.3592869884432551]
          orientation: [0, 0, -0.09805640142942555, 0.9951808590094121]
      id: Cube1
    - id: base
      primitive_poses:
        - position: [0.7709715346945548, -0.2410477445245954, 0.2792869884432551]
          orientation: [0, 0, -0.09805640142942555, 0.9951808590094121]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      primitive_poses:
        - position: [1.114240994191653, -0.3093564421887307, 0.6392869884432552]
          orientation: [0, 0, -0.09805640142942555, 0.9951808590094121]
    - primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      id: side_cap
      primitive_poses:
        - position: [0.8200100289084259, -0.2508061299051861, 0.989286988443255]
          orientation: [0, 0, -0.09805640142942555, 0.9951808590094121]
    - primitive_poses:
        - position: [0.4277020751974568, -0.1727390468604602, 0.4392869884432551]
          orientation: [0, 0, -0.09805640142942555, 0.9951808590094121]
      id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - primitive_poses:
        - position: [0.4277020751974568, -0.1727390468604602, 0.739286988443255]
          orientation: [0, 0, -0.09805640142942555, 0.9951808590094121]
      id: side_frontB
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.09805640142942555, 0.9951808590094121]
          position: [0.7026628370304195, -0.5843172040216933, 0.6392869884432552]
    - id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - position: [0.8392802323586901, 0.1022217149725025, 0.6392869884432552]
          orientation: [0, 0, -0.09805640142942555, 0.9951808590094121]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: panda