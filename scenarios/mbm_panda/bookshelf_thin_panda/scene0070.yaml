world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.6031288543847887, -0.913890147078523, -0.26]
          orientation: [0, 0, -0.6378093668911067, 0.7701942686789909]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, -0.6378093668911067, 0.7701942686789909]
          position: [0.2358870408071082, -0.6782130207157911, 0.74]
      id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can2
      primitive_poses:
        - orientation: [0, 0, -0.6378093668911067, 0.7701942686789909]
          position: [0.2891808438625041, -0.6681019353927857, -0.26]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, -0.6378093668911067, 0.7701942686789909]
          position: [0.03824193141219535, -1.02106245508756, -0.01000000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
    - primitive_poses:
        - position: [-0.130947820295345, -0.7478102040169029, -0.01000000000000001]
          orientation: [0, 0, -0.6378093668911067, 0.7701942686789909]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.63359250708957, -0.9081104771340028, 0.24]
          orientation: [0, 0, -0.6378093668911067, 0.7701942686789909]
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.6378093668911067, 0.7701942686789909]
          position: [0.3236422620396327, -0.6615637955047666, 0.24]
    - primitive_poses:
        - orientation: [0, 0, -0.6378093668911067, 0.7701942686789909]
          position: [-0.15134470394588, -1.057031489690223, 0.49]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.1868824295001347, -0.7584223122500257, 0.49]
          orientation: [0, 0, -0.6378093668911067, 0.7701942686789909]
    - primitive_poses:
        - position: [0.5268119028265396, -0.9283692640594419, 0.74]
          orientation: [0, 0, -0.6378093668911067, 0.7701942686789909]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, -0.6378093668911067, 0.7701942686789909]
          position: [-0.2445391064070609, -1.278280333979293, 0.12]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_br
      primitive_poses:
        - orientation: [0, 0, -0.6378093668911067, 0.7701942686789909]
          position: [0.7379351313715514, -1.091881910967362, 0.12]
    - id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.6378093668911067, 0.7701942686789909]
          position: [-0.3563781602142196, -0.6887957913121258, 0.12]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.6260960775643928, -0.5023973683001947, 0.12]
          orientation: [0, 0, -0.6378093668911067, 0.7701942686789909]
      id: leg_fr
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.1907784855786659, -0.890338851139744, -0.35]
          orientation: [0, 0, -0.6378093668911067, 0.7701942686789909]
      id: shelf_bottom
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.1907784855786659, -0.890338851139744, 0.15]
          orientation: [0, 0, -0.6378093668911067, 0.7701942686789909]
    - primitive_poses:
        - orientation: [0, 0, -0.6378093668911067, 0.7701942686789909]
          position: [0.1907784855786659, -0.890338851139744, -0.09999999999999998]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_middle_bottom
    - primitive_poses:
        - position: [0.1907784855786659, -0.890338851139744, 0.4000000000000001]
          orientation: [0, 0, -0.6378093668911067, 0.7701942686789909]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, -0.6378093668911067, 0.7701942686789909]
          position: [0.1907784855786659, -0.890338851139744, 0.6500000000000001]
      id: shelf_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [0.1907784855786659, -0.890338851139744, 0.9000000000000001]
          orientation: [0, 0, -0.6378093668911067, 0.7701942686789909]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      id: shelf_vert
      primitive_poses:
        - position: [0.1907784855786659, -0.890338851139744, 0.2000000000000001]
          orientation: [0, 0, -0.6378093668911067, 0.7701942686789909]
robot_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_model_name: panda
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