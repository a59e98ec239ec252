robot_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
robot_model_name: panda
world:
  collision_objects:
    - id: Cube1
      primitive_poses:
        - position: [0.8629324182930541, 0.1467970097686244, 0.3167568461295054]
          orientation: [0, 0, 0.03770794352816541, 0.9992888025965651]
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
    - primitive_poses:
        - position: [0.8629324182930541, 0.1467970097686244, 0.2367568461295053]
          orientation: [0, 0, 0.03770794352816541, 0.9992888025965651]
      id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.03770794352816541, 0.9992888025965651]
          position: [1.211937095989468, 0.1731737977842719, 0.5967568461295054]
      id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.03770794352816541, 0.9992888025965651]
          position: [0.9127902293925417, 0.1505651223422884, 0.9467568461295053]
    - id: side_frontA
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [0.5139277405966405, 0.1204202217529769, 0.3967568461295053]
          orientation: [0, 0, 0.03770794352816541, 0.9992888025965651]
    - primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      id: side_frontB
      primitive_poses:
        - position: [0.5139277405966405, 0.1204202217529769, 0.6967568461295053]
          orientation: [0, 0, 0.03770794352816541, 0.9992888025965651]
    - id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.03770794352816541, 0.9992888025965651]
          position: [0.8893092063087016, -0.2022076679277893, 0.5967568461295054]
    - primitive_poses:
        - position: [0.8365556302774066, 0.4958016874650381, 0.5967568461295054]
          orientation: [0, 0, 0.03770794352816541, 0.9992888025965651]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_right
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]