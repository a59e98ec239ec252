name: ""
world:
  collision_objects:
    - primitive_poses:
        - position: [0.8647133493072324, -0.150679616480543, 0.3167150619040564]
          orientation: [0, 0, -0.0412961380241471, 0.9991469506455448]
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      id: Cube1
    - primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.0412961380241471, 0.9991469506455448]
          position: [0.8647133493072324, -0.150679616480543, 0.2367150619040564]
      id: base
    - id: side_back
      primitive_poses:
        - orientation: [0, 0, -0.0412961380241471, 0.9991469506455448]
          position: [1.213519589596236, -0.1795622537467278, 0.5967150619040565]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - id: side_cap
      primitive_poses:
        - position: [0.9145428122056614, -0.1548057075185693, 0.9467150619040564]
          orientation: [0, 0, -0.0412961380241471, 0.9991469506455448]
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
    - id: side_frontA
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.0412961380241471, 0.9991469506455448]
          position: [0.5159071090182289, -0.1217969792143581, 0.3967150619040564]
    - primitive_poses:
        - orientation: [0, 0, -0.0412961380241471, 0.9991469506455448]
          position: [0.5159071090182289, -0.1217969792143581, 0.6967150619040564]
      id: side_frontB
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - primitive_poses:
        - position: [0.8358307120410475, -0.4994858567695464, 0.5967150619040565]
          orientation: [0, 0, -0.0412961380241471, 0.9991469506455448]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_left
    - id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - position: [0.8935959865734173, 0.1981266238084605, 0.5967150619040565]
          orientation: [0, 0, -0.0412961380241471, 0.9991469506455448]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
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