world:
  collision_objects:
    - primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
      primitive_poses:
        - position: [0.712473191308184, -0.2805751340359042, 0.3908804004271006]
          orientation: [0, 0, -0.1202993001215016, 0.9927376684654798]
      id: Cube1
    - id: base
      primitive_poses:
        - position: [0.712473191308184, -0.2805751340359042, 0.3108804004271006]
          orientation: [0, 0, -0.1202993001215016, 0.9927376684654798]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      primitive_poses:
        - position: [1.052342846181378, -0.3641730867403581, 0.6708804004271007]
          orientation: [0, 0, -0.1202993001215016, 0.9927376684654798]
    - primitive_poses:
        - orientation: [0, 0, -0.1202993001215016, 0.9927376684654798]
          position: [0.7610259991472116, -0.2925176987079691, 1.020880400427101]
      id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
    - id: side_frontA
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [0.3726035364349901, -0.1969771813314503, 0.4708804004271006]
          orientation: [0, 0, -0.1202993001215016, 0.9927376684654798]
    - id: side_frontB
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - position: [0.3726035364349901, -0.1969771813314503, 0.7708804004271006]
          orientation: [0, 0, -0.1202993001215016, 0.9927376684654798]
    - primitive_poses:
        - orientation: [0, 0, -0.1202993001215016, 0.9927376684654798]
          position: [0.6288752386037301, -0.620444788909098, 0.6708804004271007]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_left
    - id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, -0.1202993001215016, 0.9927376684654798]
          position: [0.7960711440126379, 0.0592945208372896, 0.6708804004271007]
name: ""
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
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world