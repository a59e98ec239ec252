fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_model_name: panda
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.3996447970607861, 0.9166700803354733]
          position: [0.4663626283411308, 1.036069412206626, -0.26]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.3996447970607861, 0.9166700803354733]
          position: [0.1820063024008642, 0.8907461365142696, 0.74]
      id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.3996447970607861, 0.9166700803354733]
          position: [0.1919883285390729, 0.8814741442964363, -0.26]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.7776430488778848, 0.7469307547017063, -0.01000000000000001]
          orientation: [0, 0, 0.3996447970607861, 0.9166700803354733]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7841452519340035, 0.3314380785284072, -0.01000000000000001]
          orientation: [0, 0, 0.3996447970607861, 0.9166700803354733]
    - primitive_poses:
        - orientation: [0, 0, 0.3996447970607861, 0.9166700803354733]
          position: [0.6393692075727605, 0.8753690058903684, 0.24]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.3996447970607861, 0.9166700803354733]
          position: [0.365411502970115, 0.7203867757148572, 0.24]
      id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.3996447970607861, 0.9166700803354733]
          position: [0.9551643619105399, 0.5820367532085673, 0.49]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.6259302540726004, 0.4783990470336153, 0.49]
          orientation: [0, 0, 0.3996447970607861, 0.9166700803354733]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.6642831260985589, 0.8522272453411027, 0.74]
          orientation: [0, 0, 0.3996447970607861, 0.9166700803354733]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_bl
      primitive_poses:
        - position: [1.217765314902486, 0.6110835875107978, 0.12]
          orientation: [0, 0, 0.3996447970607861, 0.9166700803354733]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_br
      primitive_poses:
        - position: [0.4850804584477565, 1.291651659875284, 0.12]
          orientation: [0, 0, 0.3996447970607861, 0.9166700803354733]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.8094244714837944, 0.17147267363796, 0.12]
          orientation: [0, 0, 0.3996447970607861, 0.9166700803354733]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.0767396150290649, 0.8520407460024462, 0.12]
          orientation: [0, 0, 0.3996447970607861, 0.9166700803354733]
      id: leg_fr
    - primitive_poses:
        - position: [0.6472524649657756, 0.7315621667566219, -0.35]
          orientation: [0, 0, 0.3996447970607861, 0.9166700803354733]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.6472524649657756, 0.7315621667566219, 0.15]
          orientation: [0, 0, 0.3996447970607861, 0.9166700803354733]
      id: shelf_middle
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [0.6472524649657756, 0.7315621667566219, -0.09999999999999998]
          orientation: [0, 0, 0.3996447970607861, 0.9166700803354733]
      id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6472524649657756, 0.7315621667566219, 0.4000000000000001]
          orientation: [0, 0, 0.3996447970607861, 0.9166700803354733]
    - primitive_poses:
        - position: [0.6472524649657756, 0.7315621667566219, 0.6500000000000001]
          orientation: [0, 0, 0.3996447970607861, 0.9166700803354733]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.3996447970607861, 0.9166700803354733]
          position: [0.6472524649657756, 0.7315621667566219, 0.9000000000000001]
    - id: shelf_vert
      primitives:
        - dimensions: [0.62, 0.04, 1.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.3996447970607861, 0.9166700803354733]
          position: [0.6472524649657756, 0.7315621667566219, 0.2000000000000001]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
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