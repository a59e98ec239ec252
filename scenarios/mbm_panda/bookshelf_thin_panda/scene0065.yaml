robot_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.1185106560737583, 0.9929527805474777]
          position: [0.8337700206441391, 0.4767038634204665, -0.26]
    - id: Can10
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.5699276669399246, 0.2915809407259765, 0.74]
          orientation: [0, 0, 0.1185106560737583, 0.9929527805474777]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      primitive_poses:
        - position: [0.5212120672817143, 0.4927579324196411, -0.26]
          orientation: [0, 0, 0.1185106560737583, 0.9929527805474777]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.1185106560737583, 0.9929527805474777]
          position: [0.9536739400538659, -0.01845394985430141, -0.01000000000000001]
      id: Can3
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6299188451450015, 0.04384007652372479, -0.01000000000000001]
          orientation: [0, 0, 0.1185106560737583, 0.9929527805474777]
    - primitive_poses:
        - position: [0.8529923536087984, 0.3973229023670109, 0.24]
          orientation: [0, 0, 0.1185106560737583, 0.9929527805474777]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.1185106560737583, 0.9929527805474777]
          position: [0.5269667226061897, 0.4689933835988453, 0.24]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can6
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can7
      primitive_poses:
        - orientation: [0, 0, 0.1185106560737583, 0.9929527805474777]
          position: [0.9105236877685248, 0.1597402632210284, 0.49]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can8
      primitive_poses:
        - orientation: [0, 0, 0.1185106560737583, 0.9929527805474777]
          position: [0.6392538197275798, 0.005290164026785879, 0.49]
    - primitive_poses:
        - orientation: [0, 0, 0.1185106560737583, 0.9929527805474777]
          position: [0.8295350630647306, 0.4941926356362076, 0.74]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.206607248217457, -0.2131781307999911, 0.12]
          orientation: [0, 0, 0.1185106560737583, 0.9929527805474777]
    - primitive_poses:
        - position: [0.9712562772715693, 0.7587323179939437, 0.12]
          orientation: [0, 0, 0.1185106560737583, 0.9929527805474777]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.6234609789410966, -0.354388713367524, 0.12]
          orientation: [0, 0, 0.1185106560737583, 0.9929527805474777]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.1185106560737583, 0.9929527805474777]
          position: [0.3881100079952083, 0.6175217354264108, 0.12]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.1185106560737583, 0.9929527805474777]
          position: [0.797358628106333, 0.2021718023132099, -0.35]
    - primitive_poses:
        - orientation: [0, 0, 0.1185106560737583, 0.9929527805474777]
          position: [0.797358628106333, 0.2021718023132099, 0.15]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.1185106560737583, 0.9929527805474777]
          position: [0.797358628106333, 0.2021718023132099, -0.09999999999999998]
    - primitive_poses:
        - position: [0.797358628106333, 0.2021718023132099, 0.4000000000000001]
          orientation: [0, 0, 0.1185106560737583, 0.9929527805474777]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.797358628106333, 0.2021718023132099, 0.6500000000000001]
          orientation: [0, 0, 0.1185106560737583, 0.9929527805474777]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.1185106560737583, 0.9929527805474777]
          position: [0.797358628106333, 0.2021718023132099, 0.9000000000000001]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.797358628106333, 0.2021718023132099, 0.2000000000000001]
          orientation: [0, 0, 0.1185106560737583, 0.9929527805474777]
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
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world