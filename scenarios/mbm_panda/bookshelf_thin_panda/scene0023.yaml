robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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
robot_model_name: panda
world:
  collision_objects:
    - primitive_poses:
        - position: [-0.02282732480982124, 1.084386978657601, -0.26]
          orientation: [0, 0, 0.6039565827010954, 0.7970172182657127]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - primitive_poses:
        - position: [-0.2840003765517766, 0.8461474481638276, 0.74]
          orientation: [0, 0, 0.6039565827010954, 0.7970172182657127]
      id: Can10
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.1525100525246711, 0.8092059824802554, -0.26]
          orientation: [0, 0, 0.6039565827010954, 0.7970172182657127]
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.6039565827010954, 0.7970172182657127]
          position: [0.6041872162459547, 0.9082307761165087, -0.01000000000000001]
    - primitive_poses:
        - position: [0.5427401547740687, 0.6138793539662943, -0.01000000000000001]
          orientation: [0, 0, 0.6039565827010954, 0.7970172182657127]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.6039565827010954, 0.7970172182657127]
          position: [-0.2047427921871446, 1.1354951042566, 0.24]
    - primitive_poses:
        - orientation: [0, 0, 0.6039565827010954, 0.7970172182657127]
          position: [-0.1768394062918153, 0.8160411773430133, 0.24]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6237343828992972, 0.9027391097792453, 0.49]
          orientation: [0, 0, 0.6039565827010954, 0.7970172182657127]
    - id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.4220618039243053, 0.6477832567032564, 0.49]
          orientation: [0, 0, 0.6039565827010954, 0.7970172182657127]
    - primitive_poses:
        - position: [-0.1906602087994576, 1.131538681798891, 0.74]
          orientation: [0, 0, 0.6039565827010954, 0.7970172182657127]
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.7433855375320836, 1.076866877272925, 0.12]
          orientation: [0, 0, 0.6039565827010954, 0.7970172182657127]
      id: leg_bl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitive_poses:
        - position: [-0.2193420534633024, 1.347339769696955, 0.12]
          orientation: [0, 0, 0.6039565827010954, 0.7970172182657127]
      id: leg_br
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.6039565827010954, 0.7970172182657127]
          position: [0.5811018020776658, 0.4992303226756937, 0.12]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_fl
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.3816257889177202, 0.7697032150997234, 0.12]
          orientation: [0, 0, 0.6039565827010954, 0.7970172182657127]
    - primitive_poses:
        - orientation: [0, 0, 0.6039565827010954, 0.7970172182657127]
          position: [0.1808798743071817, 0.9232850461863245, -0.35]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_bottom
    - primitive_poses:
        - position: [0.1808798743071817, 0.9232850461863245, 0.15]
          orientation: [0, 0, 0.6039565827010954, 0.7970172182657127]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_bottom
      primitive_poses:
        - position: [0.1808798743071817, 0.9232850461863245, -0.09999999999999998]
          orientation: [0, 0, 0.6039565827010954, 0.7970172182657127]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_middle_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.1808798743071817, 0.9232850461863245, 0.4000000000000001]
          orientation: [0, 0, 0.6039565827010954, 0.7970172182657127]
    - primitive_poses:
        - position: [0.1808798743071817, 0.9232850461863245, 0.6500000000000001]
          orientation: [0, 0, 0.6039565827010954, 0.7970172182657127]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top_top
      primitive_poses:
        - position: [0.1808798743071817, 0.9232850461863245, 0.9000000000000001]
          orientation: [0, 0, 0.6039565827010954, 0.7970172182657127]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.6039565827010954, 0.7970172182657127]
          position: [0.1808798743071817, 0.9232850461863245, 0.2000000000000001]
      id: shelf_vert
      primitives:
        - dimensions: [0.62, 0.04, 1.4]
          type: box