name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - position: [0.7022666483717471, 0.8777431557474881, -0.26]
          orientation: [0, 0, 0.319086245437508, 0.9477256818154685]
    - primitive_poses:
        - position: [0.4283740056929553, 0.742361219980848, 0.74]
          orientation: [0, 0, 0.319086245437508, 0.9477256818154685]
      id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.319086245437508, 0.9477256818154685]
          position: [0.5233901686638491, 0.6172516517886374, -0.26]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.319086245437508, 0.9477256818154685]
          position: [0.9228937827893529, 0.5872392598268867, -0.01000000000000001]
      id: Can3
    - id: Can4
      primitive_poses:
        - orientation: [0, 0, 0.319086245437508, 0.9477256818154685]
          position: [0.7644769974840671, 0.2998080915833446, -0.01000000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.319086245437508, 0.9477256818154685]
          position: [0.8108870194095444, 0.7347206710195018, 0.24]
    - primitive_poses:
        - orientation: [0, 0, 0.319086245437508, 0.9477256818154685]
          position: [0.5178519454957073, 0.6245439343588205, 0.24]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.319086245437508, 0.9477256818154685]
          position: [0.9326332340848504, 0.5744151411937017, 0.49]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.319086245437508, 0.9477256818154685]
          position: [0.7408994320957656, 0.3308531152142988, 0.49]
    - primitive_poses:
        - position: [0.8176341420363861, 0.7258366078034084, 0.74]
          orientation: [0, 0, 0.319086245437508, 0.9477256818154685]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.317427217594006, 0.3984306871334337, 0.12]
          orientation: [0, 0, 0.319086245437508, 0.9477256818154685]
    - primitive_poses:
        - orientation: [0, 0, 0.319086245437508, 0.9477256818154685]
          position: [0.7126147585636058, 1.194798623078623, 0.12]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - position: [0.8396064560268928, 0.03554321171519353, 0.12]
          orientation: [0, 0, 0.319086245437508, 0.9477256818154685]
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.319086245437508, 0.9477256818154685]
          position: [0.2347939969964924, 0.8319111476603824, 0.12]
    - id: shelf_bottom
      primitive_poses:
        - orientation: [0, 0, 0.319086245437508, 0.9477256818154685]
          position: [0.7761106072952493, 0.615170917396908, -0.35]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.319086245437508, 0.9477256818154685]
          position: [0.7761106072952493, 0.615170917396908, 0.15]
    - id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.7761106072952493, 0.615170917396908, -0.09999999999999998]
          orientation: [0, 0, 0.319086245437508, 0.9477256818154685]
    - id: shelf_middle_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.319086245437508, 0.9477256818154685]
          position: [0.7761106072952493, 0.615170917396908, 0.4000000000000001]
    - primitive_poses:
        - orientation: [0, 0, 0.319086245437508, 0.9477256818154685]
          position: [0.7761106072952493, 0.615170917396908, 0.6500000000000001]
      id: shelf_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.319086245437508, 0.9477256818154685]
          position: [0.7761106072952493, 0.615170917396908, 0.9000000000000001]
    - id: shelf_vert
      primitives:
        - dimensions: [0.62, 0.04, 1.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.319086245437508, 0.9477256818154685]
          position: [0.7761106072952493, 0.615170917396908, 0.2000000000000001]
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