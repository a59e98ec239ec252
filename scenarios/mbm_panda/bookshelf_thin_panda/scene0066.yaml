robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.4138158098073886, 0.9103606293955464]
          position: [0.9024423705432236, -0.4150875238727231, -0.26]
      id: Can1
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can10
      primitive_poses:
        - orientation: [0, 0, -0.4138158098073886, 0.9103606293955464]
          position: [0.6338973793326335, -0.2512686939718183, 0.74]
    - id: Can2
      primitive_poses:
        - position: [0.4944198453597998, -0.3729875970640989, -0.26]
          orientation: [0, 0, -0.4138158098073886, 0.9103606293955464]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
      primitive_poses:
        - position: [0.3353992165299571, -0.909933315496233, -0.01000000000000001]
          orientation: [0, 0, -0.4138158098073886, 0.9103606293955464]
    - primitive_poses:
        - position: [0.1619316777187615, -0.6631425338750115, -0.01000000000000001]
          orientation: [0, 0, -0.4138158098073886, 0.9103606293955464]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
      primitive_poses:
        - position: [0.7074207988173477, -0.5852784579512508, 0.24]
          orientation: [0, 0, -0.4138158098073886, 0.9103606293955464]
    - primitive_poses:
        - orientation: [0, 0, -0.4138158098073886, 0.9103606293955464]
          position: [0.5981900909900253, -0.2824296404387136, 0.24]
      id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3370636865970866, -0.908480769949791, 0.49]
          orientation: [0, 0, -0.4138158098073886, 0.9103606293955464]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.37034729629558, -0.4812629167216822, 0.49]
          orientation: [0, 0, -0.4138158098073886, 0.9103606293955464]
      id: Can8
    - id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.4138158098073886, 0.9103606293955464]
          position: [0.8955534786724243, -0.4210993046817983, 0.74]
    - primitive_poses:
        - position: [0.3653328123261846, -1.14925893819156, 0.12]
          orientation: [0, 0, -0.4138158098073885, 0.9103606293955464]
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.118776054466349, -0.4917459870846496, 0.12]
          orientation: [0, 0, -0.4138158098073885, 0.9103606293955464]
    - primitive_poses:
        - orientation: [0, 0, -0.4138158098073885, 0.9103606293955464]
          position: [-0.02917495833796177, -0.697192992907462, 0.12]
      id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: leg_fr
      primitive_poses:
        - orientation: [0, 0, -0.4138158098073885, 0.9103606293955464]
          position: [0.7242682838022021, -0.03968004180055126, 0.12]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: shelf_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.5448005480641934, -0.5944694899960558, -0.35]
          orientation: [0, 0, -0.4138158098073885, 0.9103606293955464]
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.4138158098073885, 0.9103606293955464]
          position: [0.5448005480641934, -0.5944694899960558, 0.15]
      id: shelf_middle
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.5448005480641934, -0.5944694899960558, -0.09999999999999998]
          orientation: [0, 0, -0.4138158098073885, 0.9103606293955464]
    - primitive_poses:
        - orientation: [0, 0, -0.4138158098073885, 0.9103606293955464]
          position: [0.5448005480641934, -0.5944694899960558, 0.4000000000000001]
      id: shelf_middle_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_top
      primitive_poses:
        - position: [0.5448005480641934, -0.5944694899960558, 0.6500000000000001]
          orientation: [0, 0, -0.4138158098073885, 0.9103606293955464]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_top_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.5448005480641934, -0.5944694899960558, 0.9000000000000001]
          orientation: [0, 0, -0.4138158098073885, 0.9103606293955464]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - orientation: [0, 0, -0.4138158098073885, 0.9103606293955464]
          position: [0.5448005480641934, -0.5944694899960558, 0.2000000000000001]
robot_model_name: panda
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
name: ""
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