world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.3357681771553804, 0.9419446540056124]
          position: [0.7441807541999639, -0.6602260566832685, -0.26]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, -0.3357681771553804, 0.9419446540056124]
          position: [0.7256011590062317, -0.2087049021698054, 0.74]
      id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.3357681771553804, 0.9419446540056124]
          position: [0.6442795007349663, -0.3082783733414726, -0.26]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.4659853222680469, -1.000859602658932, -0.01000000000000001]
          orientation: [0, 0, -0.3357681771553804, 0.9419446540056124]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.3632311846137297, -0.6524051041294003, -0.01000000000000001]
          orientation: [0, 0, -0.3357681771553804, 0.9419446540056124]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.3357681771553804, 0.9419446540056124]
          position: [0.8500444225588527, -0.5306023727404456, 0.24]
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.5436953838920314, -0.4314375645298613, 0.24]
          orientation: [0, 0, -0.3357681771553804, 0.9419446540056124]
    - primitive_poses:
        - orientation: [0, 0, -0.3357681771553804, 0.9419446540056124]
          position: [0.6216970215900574, -0.8102000079933609, 0.49]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.3357681771553804, 0.9419446540056124]
          position: [0.3254938856414981, -0.698612153163911, 0.49]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7380821758760648, -0.6676933984201682, 0.74]
          orientation: [0, 0, -0.3357681771553804, 0.9419446540056124]
      id: Can9
    - primitive_poses:
        - orientation: [0, 0, -0.3357681771553804, 0.9419446540056124]
          position: [0.5259126600362726, -1.243662687643668, 0.12]
      id: leg_bl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.158462738949713, -0.4691432252241616, 0.12]
          orientation: [0, 0, -0.3357681771553804, 0.9419446540056124]
    - id: leg_fl
      primitive_poses:
        - orientation: [0, 0, -0.3357681771553804, 0.9419446540056124]
          position: [0.06120098258456894, -0.8641326402956037, 0.12]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: leg_fr
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.693751061498009, -0.0896131778760976, 0.12]
          orientation: [0, 0, -0.3357681771553804, 0.9419446540056124]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.3357681771553804, 0.9419446540056124]
          position: [0.6098318607671408, -0.6666379327598827, -0.35]
    - id: shelf_middle
      primitive_poses:
        - position: [0.6098318607671408, -0.6666379327598827, 0.15]
          orientation: [0, 0, -0.3357681771553804, 0.9419446540056124]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_middle_bottom
      primitive_poses:
        - orientation: [0, 0, -0.3357681771553804, 0.9419446540056124]
          position: [0.6098318607671408, -0.6666379327598827, -0.09999999999999998]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.3357681771553804, 0.9419446540056124]
          position: [0.6098318607671408, -0.6666379327598827, 0.4000000000000001]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.6098318607671408, -0.6666379327598827, 0.6500000000000001]
          orientation: [0, 0, -0.3357681771553804, 0.9419446540056124]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.3357681771553804, 0.9419446540056124]
          position: [0.6098318607671408, -0.6666379327598827, 0.9000000000000001]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - orientation: [0, 0, -0.3357681771553804, 0.9419446540056124]
          position: [0.6098318607671408, -0.6666379327598827, 0.2000000000000001]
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
robot_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_model_name: panda