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
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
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
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.4456145688598706, -0.8711259430224454, -0.26]
          orientation: [0, 0, -0.6424743867690401, 0.7663071592682309]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.3182571190566826, -0.589017871675119, 0.74]
          orientation: [0, 0, -0.6424743867690401, 0.7663071592682309]
      id: Can10
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.2588888749545032, -0.5995361523998498, -0.26]
          orientation: [0, 0, -0.6424743867690401, 0.7663071592682309]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.6424743867690401, 0.7663071592682309]
          position: [-0.1645774539764231, -0.9792337553595778, -0.01000000000000001]
      id: Can3
    - id: Can4
      primitive_poses:
        - position: [-0.1333301214609106, -0.6690256509063092, -0.01000000000000001]
          orientation: [0, 0, -0.6424743867690401, 0.7663071592682309]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.5995848964304751, -0.8438469969603213, 0.24]
          orientation: [0, 0, -0.6424743867690401, 0.7663071592682309]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.4614469645653029, -0.5636489052391518, 0.24]
          orientation: [0, 0, -0.6424743867690401, 0.7663071592682309]
    - primitive_poses:
        - position: [-0.09518589473052413, -0.9669396423853259, 0.49]
          orientation: [0, 0, -0.6424743867690401, 0.7663071592682309]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can7
    - primitive_poses:
        - position: [-0.09259521467084443, -0.6618086413519045, 0.49]
          orientation: [0, 0, -0.6424743867690401, 0.7663071592682309]
      id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, -0.6424743867690401, 0.7663071592682309]
          position: [0.4142130105541265, -0.8766893618240079, 0.74]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: leg_bl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [-0.2725650081708234, -1.20148059979475, 0.12]
          orientation: [0, 0, -0.6424743867690402, 0.7663071592682309]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, -0.6424743867690402, 0.7663071592682309]
          position: [0.7121004362843404, -1.027027275103258, 0.12]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_fl
      primitive_poses:
        - orientation: [0, 0, -0.6424743867690402, 0.7663071592682309]
          position: [-0.3772370029857182, -0.6106813331216512, 0.12]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, -0.6424743867690402, 0.7663071592682309]
          position: [0.6074284414694455, -0.4362280084301597, 0.12]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_bottom
      primitive_poses:
        - orientation: [0, 0, -0.6424743867690402, 0.7663071592682309]
          position: [0.1674317166493111, -0.8188543041124545, -0.35]
    - id: shelf_middle
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.1674317166493111, -0.8188543041124545, 0.15]
          orientation: [0, 0, -0.6424743867690402, 0.7663071592682309]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.6424743867690402, 0.7663071592682309]
          position: [0.1674317166493111, -0.8188543041124545, -0.09999999999999998]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.6424743867690402, 0.7663071592682309]
          position: [0.1674317166493111, -0.8188543041124545, 0.4000000000000001]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.1674317166493111, -0.8188543041124545, 0.6500000000000001]
          orientation: [0, 0, -0.6424743867690402, 0.7663071592682309]
      id: shelf_top
    - primitive_poses:
        - position: [0.1674317166493111, -0.8188543041124545, 0.9000000000000001]
          orientation: [0, 0, -0.6424743867690402, 0.7663071592682309]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, -0.6424743867690402, 0.7663071592682309]
          position: [0.1674317166493111, -0.8188543041124545, 0.2000000000000001]
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      id: shelf_vert