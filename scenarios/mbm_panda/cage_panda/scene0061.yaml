name: ""
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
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
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - primitive_poses:
        - position: [0.8329949963760495, -0.1952715609910546, 0.316555574905747]
          orientation: [0, 0, -0.06235624997926979, 0.9980539554996627]
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
      id: Cube1
    - primitive_poses:
        - position: [0.8329949963760495, -0.1952715609910546, 0.236555574905747]
          orientation: [0, 0, -0.06235624997926979, 0.9980539554996627]
      id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - primitive_poses:
        - orientation: [0, 0, -0.06235624997926979, 0.9980539554996627]
          position: [1.180273185038015, -0.2388359923504098, 0.5965555749057472]
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      id: side_back
    - id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.06235624997926979, 0.9980539554996627]
          position: [0.8826061661849018, -0.2014950511852482, 0.946555574905747]
    - primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.06235624997926979, 0.9980539554996627]
          position: [0.4857168077140835, -0.1517071296316994, 0.396555574905747]
      id: side_frontA
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      id: side_frontB
      primitive_poses:
        - orientation: [0, 0, -0.06235624997926979, 0.9980539554996627]
          position: [0.4857168077140835, -0.1517071296316994, 0.696555574905747]
    - id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.06235624997926979, 0.9980539554996627]
          position: [0.7894305650166944, -0.5425497496530205, 0.5965555749057472]
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_right
      primitive_poses:
        - position: [0.8765594277354047, 0.1520066276709113, 0.5965555749057472]
          orientation: [0, 0, -0.06235624997926979, 0.9980539554996627]