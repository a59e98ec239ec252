name: ""
world:
  collision_objects:
    - id: Cube1
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
      primitive_poses:
        - position: [0.7269894140702493, 0.1181701012837723, 0.3031208758302447]
          orientation: [0, 0, 0.02369547817569356, 0.9997192227390775]
    - id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - position: [0.7269894140702493, 0.1181701012837723, 0.2231208758302446]
          orientation: [0, 0, 0.02369547817569356, 0.9997192227390775]
    - id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.02369547817569356, 0.9997192227390775]
          position: [1.076596381090067, 0.1347522788007369, 0.5831208758302447]
    - id: side_cap
      primitive_poses:
        - orientation: [0, 0, 0.02369547817569356, 0.9997192227390775]
          position: [0.7769332665016517, 0.1205389837861958, 0.9331208758302446]
      primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
    - primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [0.3773824470504316, 0.1015879237668077, 0.3831208758302446]
          orientation: [0, 0, 0.02369547817569356, 0.9997192227390775]
      id: side_frontA
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      id: side_frontB
      primitive_poses:
        - position: [0.3773824470504316, 0.1015879237668077, 0.6831208758302446]
          orientation: [0, 0, 0.02369547817569356, 0.9997192227390775]
    - primitive_poses:
        - orientation: [0, 0, 0.02369547817569356, 0.9997192227390775]
          position: [0.7435715915872139, -0.2314368657360454, 0.5831208758302447]
      id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
    - id: side_right
      primitive_poses:
        - orientation: [0, 0, 0.02369547817569356, 0.9997192227390775]
          position: [0.7104072365532847, 0.4677770683035899, 0.5831208758302447]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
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
robot_model_name: panda
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]