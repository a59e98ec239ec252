world:
  collision_objects:
    - id: Cube1
      primitive_poses:
        - orientation: [0, 0, -0.1105226943670822, 0.9938736006303017]
          position: [0.8322862896533351, -0.1070654186574798, 0.271836484118427]
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
    - primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.1105226943670822, 0.9938736006303017]
          position: [0.8322862896533351, -0.1070654186574798, 0.191836484118427]
      id: base
    - primitive_poses:
        - position: [1.173735603474223, -0.1839573303988618, 0.5518364841184271]
          orientation: [0, 0, -0.1105226943670822, 0.9938736006303017]
      id: side_back
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
    - primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      primitive_poses:
        - position: [0.8810647630563191, -0.1180499774776772, 0.901836484118427]
          orientation: [0, 0, -0.1105226943670822, 0.9938736006303017]
      id: side_cap
    - primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      id: side_frontA
      primitive_poses:
        - orientation: [0, 0, -0.1105226943670822, 0.9938736006303017]
          position: [0.4908369758324467, -0.03017350691609778, 0.351836484118427]
    - id: side_frontB
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.1105226943670822, 0.9938736006303017]
          position: [0.4908369758324467, -0.03017350691609778, 0.651836484118427]
    - id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - position: [0.7553943779119531, -0.4485147324783683, 0.5518364841184271]
          orientation: [0, 0, -0.1105226943670822, 0.9938736006303017]
    - primitive_poses:
        - orientation: [0, 0, -0.1105226943670822, 0.9938736006303017]
          position: [0.9091782013947171, 0.2343838951634086, 0.5518364841184271]
      id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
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