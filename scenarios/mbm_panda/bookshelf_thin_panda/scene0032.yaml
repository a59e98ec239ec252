world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.234852920535641, 0.972030918086395]
          position: [1.032885544930827, -0.1016402297748359, -0.26]
    - primitive_poses:
        - orientation: [0, 0, -0.234852920535641, 0.972030918086395]
          position: [0.686128089224235, -0.1202705529498958, 0.74]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can10
    - id: Can2
      primitive_poses:
        - position: [0.6921925323928169, -0.1084531314346028, -0.26]
          orientation: [0, 0, -0.234852920535641, 0.972030918086395]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.7215360300772972, -0.7083486040354313, -0.01000000000000001]
          orientation: [0, 0, -0.234852920535641, 0.972030918086395]
    - primitive_poses:
        - position: [0.4410250336473646, -0.5978883724133497, -0.01000000000000001]
          orientation: [0, 0, -0.234852920535641, 0.972030918086395]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [1.030701909281813, -0.1058953513388257, 0.24]
          orientation: [0, 0, -0.234852920535641, 0.972030918086395]
      id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.234852920535641, 0.972030918086395]
          position: [0.7034082653010599, -0.08659769645150245, 0.24]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.234852920535641, 0.972030918086395]
          position: [0.8346019507400891, -0.4880237355612633, 0.49]
    - primitive_poses:
        - orientation: [0, 0, -0.234852920535641, 0.972030918086395]
          position: [0.5052827768945746, -0.4726731108526893, 0.49]
      id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.059342676576989, -0.05008478304098553, 0.74]
          orientation: [0, 0, -0.234852920535641, 0.972030918086395]
      id: Can9
    - primitive_poses:
        - position: [0.8394175096132368, -0.9166902143124773, 0.12]
          orientation: [0, 0, -0.2348529205356411, 0.972030918086395]
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - orientation: [0, 0, -0.2348529205356411, 0.972030918086395]
          position: [1.295986109540298, -0.02700200288071761, 0.12]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - orientation: [0, 0, -0.2348529205356411, 0.972030918086395]
          position: [0.3056045827541811, -0.642749054356241, 0.12]
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7621731826812417, 0.2469391570755188, 0.12]
          orientation: [0, 0, -0.2348529205356411, 0.972030918086395]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.2348529205356411, 0.972030918086395]
          position: [0.8007953461472394, -0.3348755286184792, -0.35]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8007953461472394, -0.3348755286184792, 0.15]
          orientation: [0, 0, -0.2348529205356411, 0.972030918086395]
    - primitive_poses:
        - orientation: [0, 0, -0.2348529205356411, 0.972030918086395]
          position: [0.8007953461472394, -0.3348755286184792, -0.09999999999999998]
      id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_middle_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.8007953461472394, -0.3348755286184792, 0.4000000000000001]
          orientation: [0, 0, -0.2348529205356411, 0.972030918086395]
    - primitive_poses:
        - position: [0.8007953461472394, -0.3348755286184792, 0.6500000000000001]
          orientation: [0, 0, -0.2348529205356411, 0.972030918086395]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.2348529205356411, 0.972030918086395]
          position: [0.8007953461472394, -0.3348755286184792, 0.9000000000000001]
    - id: shelf_vert
      primitives:
        - dimensions: [0.62, 0.04, 1.4]
          type: box
      primitive_poses:
        - position: [0.8007953461472394, -0.3348755286184792, 0.2000000000000001]
          orientation: [0, 0, -0.2348529205356411, 0.972030918086395]
name: ""
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_model_name: panda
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