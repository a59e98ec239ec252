name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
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
world:
  collision_objects:
    - primitive_poses:
        - position: [0.3440632653876159, 1.020742376953944, -0.26]
          orientation: [0, 0, 0.4920801432083136, 0.8705499024525164]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4920801432083136, 0.8705499024525164]
          position: [0.1868411618845169, 0.7652237316786236, 0.74]
    - primitive_poses:
        - position: [0.1212025410270141, 0.8047339186537233, -0.26]
          orientation: [0, 0, 0.4920801432083136, 0.8705499024525164]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4920801432083136, 0.8705499024525164]
          position: [0.5998949561666819, 0.8667483136298453, -0.01000000000000001]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6514263878702304, 0.4855735972796409, -0.01000000000000001]
          orientation: [0, 0, 0.4920801432083136, 0.8705499024525164]
    - primitive_poses:
        - position: [0.2833284918511267, 1.057300766313259, 0.24]
          orientation: [0, 0, 0.4920801432083136, 0.8705499024525164]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4920801432083136, 0.8705499024525164]
          position: [-0.005593034316753204, 0.881056620502127, 0.24]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.764821114940618, 0.7674734768780251, 0.49]
          orientation: [0, 0, 0.4920801432083136, 0.8705499024525164]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4920801432083136, 0.8705499024525164]
          position: [0.528377962287595, 0.5596407583236844, 0.49]
    - primitive_poses:
        - position: [0.3773209599014305, 1.000723404717245, 0.74]
          orientation: [0, 0, 0.4920801432083136, 0.8705499024525164]
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [1.023239299049887, 0.8453599399309163, 0.12]
          orientation: [0, 0, 0.4920801432083134, 0.8705499024525164]
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.1664786577122523, 1.361074205251088, 0.12]
          orientation: [0, 0, 0.4920801432083134, 0.8705499024525164]
      id: leg_br
    - primitive_poses:
        - position: [0.7138107398577844, 0.3313035551283353, 0.12]
          orientation: [0, 0, 0.4920801432083134, 0.8705499024525164]
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.4920801432083134, 0.8705499024525164]
          position: [-0.1429499014798506, 0.8470178204485069, 0.12]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4401446987850184, 0.8461888801897117, -0.35]
          orientation: [0, 0, 0.4920801432083134, 0.8705499024525164]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.4920801432083134, 0.8705499024525164]
          position: [0.4401446987850184, 0.8461888801897117, 0.15]
    - primitive_poses:
        - position: [0.4401446987850184, 0.8461888801897117, -0.09999999999999998]
          orientation: [0, 0, 0.4920801432083134, 0.8705499024525164]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.4401446987850184, 0.8461888801897117, 0.4000000000000001]
          orientation: [0, 0, 0.4920801432083134, 0.8705499024525164]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.4401446987850184, 0.8461888801897117, 0.6500000000000001]
          orientation: [0, 0, 0.4920801432083134, 0.8705499024525164]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4401446987850184, 0.8461888801897117, 0.9000000000000001]
          orientation: [0, 0, 0.4920801432083134, 0.8705499024525164]
    - primitive_poses:
        - orientation: [0, 0, 0.4920801432083134, 0.8705499024525164]
          position: [0.4401446987850184, 0.8461888801897117, 0.2000000000000001]
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
robot_model_name: panda