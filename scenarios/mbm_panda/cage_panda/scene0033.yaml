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
robot_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""
world:
  collision_objects:
    - primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
      primitive_poses:
        - position: [0.7561080137290105, 0.04038068966631207, 0.2426669416562526]
          orientation: [0, 0, -0.02197116834186922, 0.9997586047450121]
      id: Cube1
    - id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.02197116834186922, 0.9997586047450121]
          position: [0.7561080137290105, 0.04038068966631207, 0.1626669416562526]
    - primitive_poses:
        - orientation: [0, 0, -0.02197116834186922, 0.9997586047450121]
          position: [1.105770101162196, 0.02500458444205261, 0.5226669416562527]
      id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - primitive_poses:
        - orientation: [0, 0, -0.02197116834186922, 0.9997586047450121]
          position: [0.8060597405051798, 0.03818410320570358, 0.8726669416562526]
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      id: side_cap
    - id: side_frontA
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [0.4064459262958253, 0.05575679489057154, 0.3226669416562526]
          orientation: [0, 0, -0.02197116834186922, 0.9997586047450121]
    - primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.02197116834186922, 0.9997586047450121]
          position: [0.4064459262958253, 0.05575679489057154, 0.6226669416562526]
      id: side_frontB
    - primitive_poses:
        - position: [0.740731908504751, -0.3092813977668732, 0.5226669416562527]
          orientation: [0, 0, -0.02197116834186922, 0.9997586047450121]
      id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
    - primitive_poses:
        - position: [0.77148411895327, 0.3900427770994973, 0.5226669416562527]
          orientation: [0, 0, -0.02197116834186922, 0.9997586047450121]
      id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box