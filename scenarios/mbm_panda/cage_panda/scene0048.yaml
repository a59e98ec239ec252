robot_model_name: panda
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - id: Cube1
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
      primitive_poses:
        - position: [0.7372067920208569, -0.07713174433138474, 0.248043529691286]
          orientation: [0, 0, 0.01249456019236205, 0.9999219399361129]
    - primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [0.7372067920208569, -0.07713174433138474, 0.168043529691286]
          orientation: [0, 0, 0.01249456019236205, 0.9999219399361129]
      id: base
    - primitive_poses:
        - position: [1.087097512196776, -0.06838623492504811, 0.5280435296912861]
          orientation: [0, 0, 0.01249456019236205, 0.9999219399361129]
      id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - primitive_poses:
        - orientation: [0, 0, 0.01249456019236205, 0.9999219399361129]
          position: [0.7871911806174168, -0.07588238584476523, 0.878043529691286]
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      id: side_cap
    - primitive_poses:
        - position: [0.3873160718449372, -0.08587725373772138, 0.328043529691286]
          orientation: [0, 0, 0.01249456019236205, 0.9999219399361129]
      id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [0.3873160718449372, -0.08587725373772138, 0.628043529691286]
          orientation: [0, 0, 0.01249456019236205, 0.9999219399361129]
      id: side_frontB
    - primitive_poses:
        - position: [0.7459523014271936, -0.4270224645073043, 0.5280435296912861]
          orientation: [0, 0, 0.01249456019236205, 0.9999219399361129]
      id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
    - id: side_right
      primitive_poses:
        - position: [0.7284612826145203, 0.2727589758445349, 0.5280435296912861]
          orientation: [0, 0, 0.01249456019236205, 0.9999219399361129]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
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