robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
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
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.23637628592494, 0.9716615930725733]
          position: [0.7929362220660847, 0.2877185784333706, 0.2900875798797343]
      id: Cube1
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
    - primitive_poses:
        - position: [0.7929362220660847, 0.2877185784333706, 0.2100875798797343]
          orientation: [0, 0, 0.23637628592494, 0.9716615930725733]
      id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.23637628592494, 0.9716615930725733]
          position: [1.103824598082716, 0.4484930094158543, 0.5700875798797344]
      id: side_back
    - id: side_cap
      primitive_poses:
        - position: [0.8373488472113177, 0.3106863542880111, 0.9200875798797342]
          orientation: [0, 0, 0.23637628592494, 0.9716615930725733]
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      id: side_frontA
      primitive_poses:
        - position: [0.4820478460494529, 0.1269441474508869, 0.3700875798797343]
          orientation: [0, 0, 0.23637628592494, 0.9716615930725733]
    - primitive_poses:
        - orientation: [0, 0, 0.23637628592494, 0.9716615930725733]
          position: [0.4820478460494529, 0.1269441474508869, 0.6700875798797342]
      id: side_frontB
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.23637628592494, 0.9716615930725733]
          position: [0.9537106530485684, -0.02316979758326111, 0.5700875798797344]
    - primitive_poses:
        - position: [0.632161791083601, 0.5986069544500023, 0.5700875798797344]
          orientation: [0, 0, 0.23637628592494, 0.9716615930725733]
      id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
robot_model_name: panda
name: ""