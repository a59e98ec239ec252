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
world:
  collision_objects:
    - id: Cube1
      primitive_poses:
        - position: [0.8009507556587659, 0.06603381998673208, 0.2836894671199514]
          orientation: [0, 0, -0.01235773661907425, 0.9999236402574216]
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
    - primitive_poses:
        - position: [0.8009507556587659, 0.06603381998673208, 0.2036894671199513]
          orientation: [0, 0, -0.01235773661907425, 0.9999236402574216]
      id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - id: side_back
      primitive_poses:
        - orientation: [0, 0, -0.01235773661907425, 0.9999236402574216]
          position: [1.150843856100723, 0.05738406489689107, 0.5636894671199515]
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      id: side_cap
      primitive_poses:
        - position: [0.8509354842933312, 0.06479814068818336, 0.9136894671199514]
          orientation: [0, 0, -0.01235773661907425, 0.9999236402574216]
    - primitive_poses:
        - orientation: [0, 0, -0.01235773661907425, 0.9999236402574216]
          position: [0.4510576552168084, 0.0746835750765731, 0.3636894671199513]
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      id: side_frontA
    - primitive_poses:
        - orientation: [0, 0, -0.01235773661907425, 0.9999236402574216]
          position: [0.4510576552168084, 0.0746835750765731, 0.6636894671199514]
      id: side_frontB
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - primitive_poses:
        - orientation: [0, 0, -0.01235773661907425, 0.9999236402574216]
          position: [0.7923010005689249, -0.2838592804552255, 0.5636894671199515]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_left
    - id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - position: [0.8096005107486069, 0.4159269204286896, 0.5636894671199515]
          orientation: [0, 0, -0.01235773661907425, 0.9999236402574216]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]