robot_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - primitive_poses:
        - position: [0.250587904114047, 1.036492389904502, -0.26]
          orientation: [0, 0, 0.4119088939276215, 0.9112250342825988]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - id: Can10
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.4119088939276215, 0.9112250342825988]
          position: [0.2439330380532086, 0.6427133544331746, 0.74]
    - primitive_poses:
        - orientation: [0, 0, 0.4119088939276215, 0.9112250342825988]
          position: [0.2812042179424864, 0.6099117003471553, -0.26]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.4119088939276215, 0.9112250342825988]
          position: [0.7430375809793115, 0.6030968278833125, -0.01000000000000001]
      id: Can3
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
      primitive_poses:
        - orientation: [0, 0, 0.4119088939276215, 0.9112250342825988]
          position: [0.6924304656741989, 0.2479993281266069, -0.01000000000000001]
    - primitive_poses:
        - position: [0.4441452244568401, 0.8661462863853157, 0.24]
          orientation: [0, 0, 0.4119088939276215, 0.9112250342825988]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4119088939276215, 0.9112250342825988]
          position: [0.3095540567061436, 0.5849615483186325, 0.24]
    - id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.4119088939276215, 0.9112250342825988]
          position: [0.7849261944380268, 0.5662314586382936, 0.49]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4119088939276215, 0.9112250342825988]
          position: [0.5507580348135874, 0.3726825306552219, 0.49]
    - primitive_poses:
        - position: [0.5086069724970159, 0.8094147322119457, 0.74]
          orientation: [0, 0, 0.4119088939276215, 0.9112250342825988]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.4119088939276215, 0.9112250342825988]
          position: [1.092704482532675, 0.56178556540487, 0.12]
      id: leg_bl
    - primitive_poses:
        - position: [0.3420210905516661, 1.222447691611517, 0.12]
          orientation: [0, 0, 0.4119088939276215, 0.9112250342825988]
      id: leg_br
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.6963072068086864, 0.1113755302162649, 0.12]
          orientation: [0, 0, 0.4119088939276215, 0.9112250342825988]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.4119088939276215, 0.9112250342825988]
          position: [-0.05437618517232209, 0.7720376564229119, 0.12]
    - primitive_poses:
        - position: [0.5191641486801762, 0.666911610913891, -0.35]
          orientation: [0, 0, 0.4119088939276215, 0.9112250342825988]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.4119088939276215, 0.9112250342825988]
          position: [0.5191641486801762, 0.666911610913891, 0.15]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.5191641486801762, 0.666911610913891, -0.09999999999999998]
          orientation: [0, 0, 0.4119088939276215, 0.9112250342825988]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.5191641486801762, 0.666911610913891, 0.4000000000000001]
          orientation: [0, 0, 0.4119088939276215, 0.9112250342825988]
      id: shelf_middle_top
    - primitive_poses:
        - position: [0.5191641486801762, 0.666911610913891, 0.6500000000000001]
          orientation: [0, 0, 0.4119088939276215, 0.9112250342825988]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.4119088939276215, 0.9112250342825988]
          position: [0.5191641486801762, 0.666911610913891, 0.9000000000000001]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_vert
      primitive_poses:
        - position: [0.5191641486801762, 0.666911610913891, 0.2000000000000001]
          orientation: [0, 0, 0.4119088939276215, 0.9112250342825988]
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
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
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world