fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
robot_model_name: panda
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
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
      id: Cube1
      primitive_poses:
        - orientation: [0, 0, 0.001450549146025488, 0.999998947953034]
          position: [0.7626444248788328, -0.09039329852440975, 0.3766991515003241]
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - position: [0.7626444248788328, -0.09039329852440975, 0.2966991515003241]
          orientation: [0, 0, 0.001450549146025488, 0.999998947953034]
      id: base
    - primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      primitive_poses:
        - position: [1.112642952013855, -0.08937791519042398, 0.6566991515003242]
          orientation: [0, 0, 0.001450549146025488, 0.999998947953034]
      id: side_back
    - id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      primitive_poses:
        - position: [0.8126442144695503, -0.09024824376241178, 1.006699151500324]
          orientation: [0, 0, 0.001450549146025488, 0.999998947953034]
    - primitive_poses:
        - position: [0.4126458977438103, -0.09140868185839551, 0.456699151500324]
          orientation: [0, 0, 0.001450549146025488, 0.999998947953034]
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      id: side_frontA
    - id: side_frontB
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - position: [0.4126458977438103, -0.09140868185839551, 0.7566991515003241]
          orientation: [0, 0, 0.001450549146025488, 0.999998947953034]
    - id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [0.7636598082128185, -0.4403918256594322, 0.6566991515003242]
          orientation: [0, 0, 0.001450549146025488, 0.999998947953034]
    - primitive_poses:
        - position: [0.761629041544847, 0.2596052286106127, 0.6566991515003242]
          orientation: [0, 0, 0.001450549146025488, 0.999998947953034]
      id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box