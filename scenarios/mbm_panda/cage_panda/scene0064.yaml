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
robot_model_name: panda
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.2227113085513046, 0.9748844408663857]
          position: [0.6219448223872341, -0.4162645430927422, 0.2688070004219211]
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      id: Cube1
    - primitive_poses:
        - orientation: [0, 0, -0.2227113085513046, 0.9748844408663857]
          position: [0.6219448223872341, -0.4162645430927422, 0.1888070004219211]
      id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      id: side_back
      primitive_poses:
        - position: [0.93722459351759, -0.568246995750904, 0.5488070004219211]
          orientation: [0, 0, -0.2227113085513046, 0.9748844408663857]
    - id: side_cap
      primitive_poses:
        - orientation: [0, 0, -0.2227113085513046, 0.9748844408663857]
          position: [0.6669847896915706, -0.4379763220439082, 0.898807000421921]
      primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.2227113085513046, 0.9748844408663857]
          position: [0.3066650512568782, -0.2642820904345805, 0.348807000421921]
      id: side_frontA
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      id: side_frontB
      primitive_poses:
        - position: [0.3066650512568782, -0.2642820904345805, 0.648807000421921]
          orientation: [0, 0, -0.2227113085513046, 0.9748844408663857]
    - id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.2227113085513046, 0.9748844408663857]
          position: [0.4699623697290724, -0.7315443142230982, 0.5488070004219211]
    - id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [0.773927275045396, -0.1009847719623864, 0.5488070004219211]
          orientation: [0, 0, -0.2227113085513046, 0.9748844408663857]
robot_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]