robot_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.4551643565396586, 0.8904074396229169]
          position: [0.7712995519299257, -0.5800786713822746, -0.26]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.4551643565396586, 0.8904074396229169]
          position: [0.6425711834945669, -0.3029749807894806, 0.74]
      id: Can10
    - primitive_poses:
        - position: [0.5296197892685808, -0.3845849714863078, -0.26]
          orientation: [0, 0, -0.4551643565396586, 0.8904074396229169]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5098487787158561, -0.7689828926704934, -0.01000000000000001]
          orientation: [0, 0, -0.4551643565396586, 0.8904074396229169]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2088644631701544, -0.6163381017440658, -0.01000000000000001]
          orientation: [0, 0, -0.4551643565396586, 0.8904074396229169]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7913331443445485, -0.5656039382301518, 0.24]
          orientation: [0, 0, -0.4551643565396586, 0.8904074396229169]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6328361299223144, -0.3100087818054742, 0.24]
          orientation: [0, 0, -0.4551643565396586, 0.8904074396229169]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.328254010657465, -0.9001893061317292, 0.49]
          orientation: [0, 0, -0.4551643565396586, 0.8904074396229169]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.0823407877818009, -0.70775437900323, 0.49]
          orientation: [0, 0, -0.4551643565396586, 0.8904074396229169]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8424916166016453, -0.5286407606299497, 0.74]
          orientation: [0, 0, -0.4551643565396586, 0.8904074396229169]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.276740888036609, -1.184150666470328, 0.12]
          orientation: [0, 0, -0.4551643565396588, 0.8904074396229169]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.087304346664789, -0.5984998493986513, 0.12]
          orientation: [0, 0, -0.4551643565396588, 0.8904074396229169]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.07464960220639705, -0.6978125912934201, 0.12]
          orientation: [0, 0, -0.4551643565396588, 0.8904074396229169]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.735913856421783, -0.1121617742217434, 0.12]
          orientation: [0, 0, -0.4551643565396588, 0.8904074396229169]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.506327372229196, -0.6481562203460358, -0.35]
          orientation: [0, 0, -0.4551643565396588, 0.8904074396229169]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.506327372229196, -0.6481562203460358, 0.15]
          orientation: [0, 0, -0.4551643565396588, 0.8904074396229169]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.506327372229196, -0.6481562203460358, -0.09999999999999998]
          orientation: [0, 0, -0.4551643565396588, 0.8904074396229169]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.506327372229196, -0.6481562203460358, 0.4000000000000001]
          orientation: [0, 0, -0.4551643565396588, 0.8904074396229169]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.506327372229196, -0.6481562203460358, 0.6500000000000001]
          orientation: [0, 0, -0.4551643565396588, 0.8904074396229169]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.506327372229196, -0.6481562203460358, 0.9000000000000001]
          orientation: [0, 0, -0.4551643565396588, 0.8904074396229169]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.506327372229196, -0.6481562203460358, 0.2000000000000001]
          orientation: [0, 0, -0.4551643565396588, 0.8904074396229169]