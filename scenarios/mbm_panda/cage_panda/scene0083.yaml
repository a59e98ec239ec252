robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
world:
  collision_objects:
    - id: Cube1
      primitive_poses:
        - orientation: [0, 0, -0.07727159042051518, 0.9970100808486764]
          position: [0.7436646635383928, -0.02534868123792008, 0.3579382792170707]
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
    - primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - position: [0.7436646635383928, -0.02534868123792008, 0.2779382792170706]
          orientation: [0, 0, -0.07727159042051518, 0.9970100808486764]
      id: base
    - id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.07727159042051518, 0.9970100808486764]
          position: [1.089485034458112, -0.07927706946664462, 0.6379382792170707]
    - id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.07727159042051518, 0.9970100808486764]
          position: [0.7930675736697811, -0.03305273669916645, 0.9879382792170706]
    - id: side_frontA
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.07727159042051518, 0.9970100808486764]
          position: [0.3978442926186738, 0.02857970699080448, 0.4379382792170706]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - position: [0.3978442926186738, 0.02857970699080448, 0.7379382792170706]
          orientation: [0, 0, -0.07727159042051518, 0.9970100808486764]
      id: side_frontB
    - id: side_left
      primitive_poses:
        - position: [0.6897362753096682, -0.371169052157639, 0.6379382792170707]
          orientation: [0, 0, -0.07727159042051518, 0.9970100808486764]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
    - id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [0.7975930517671174, 0.3204716896817988, 0.6379382792170707]
          orientation: [0, 0, -0.07727159042051518, 0.9970100808486764]