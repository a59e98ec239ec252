robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
world:
  collision_objects:
    - id: Cube1
      primitive_poses:
        - position: [0.7366681655921443, 0.2480586829107473, 0.3768747493783194]
          orientation: [0, 0, 0.2086692605416062, 0.9779862676464426]
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
    - id: base
      primitive_poses:
        - position: [0.7366681655921443, 0.2480586829107473, 0.2968747493783194]
          orientation: [0, 0, 0.2086692605416062, 0.9779862676464426]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - primitive_poses:
        - position: [1.056188163385658, 0.3909116528134872, 0.6568747493783195]
          orientation: [0, 0, 0.2086692605416062, 0.9779862676464426]
      id: side_back
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
    - primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
      id: side_cap
      primitive_poses:
        - position: [0.7823138795626461, 0.2684662500397101, 1.006874749378319]
          orientation: [0, 0, 0.2086692605416062, 0.9779862676464426]
    - id: side_frontA
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.2086692605416062, 0.9779862676464426]
          position: [0.4171481677986307, 0.1052057130080073, 0.4568747493783194]
    - id: side_frontB
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.2086692605416062, 0.9779862676464426]
          position: [0.4171481677986307, 0.1052057130080073, 0.7568747493783193]
    - primitive_poses:
        - position: [0.8795211354948842, -0.07146131488276619, 0.6568747493783195]
          orientation: [0, 0, 0.2086692605416062, 0.9779862676464426]
      id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
    - id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.2086692605416062, 0.9779862676464426]
          position: [0.5938151956894044, 0.5675786807042609, 0.6568747493783195]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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