world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.1275079669285708, 0.9217031831400094, -0.26]
          orientation: [0, 0, 0.6178740579116035, 0.7862770812886818]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, 0.6178740579116035, 0.7862770812886818]
          position: [0.0819320985446251, 0.6240385600671943, 0.74]
      id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
      primitive_poses:
        - position: [0.04718585914973077, 0.632494579543313, -0.26]
          orientation: [0, 0, 0.6178740579116035, 0.7862770812886818]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.616787546804203, 0.8026296451471913, -0.01000000000000001]
          orientation: [0, 0, 0.6178740579116035, 0.7862770812886818]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5453035350773308, 0.5112701580693247, -0.01000000000000001]
          orientation: [0, 0, 0.6178740579116035, 0.7862770812886818]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.1569475111274272, 0.9145386276816664, 0.24]
          orientation: [0, 0, 0.6178740579116035, 0.7862770812886818]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.08882237141812056, 0.6223617086257514, 0.24]
          orientation: [0, 0, 0.6178740579116035, 0.7862770812886818]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5093513224628051, 0.8287758647465706, 0.49]
          orientation: [0, 0, 0.6178740579116035, 0.7862770812886818]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5775246044717683, 0.5034286766576479, 0.49]
          orientation: [0, 0, 0.6178740579116035, 0.7862770812886818]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.02195680953796863, 0.9580776824471344, 0.74]
          orientation: [0, 0, 0.6178740579116035, 0.7862770812886818]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.8292288024549319, 0.9567663369697244, 0.12]
          orientation: [0, 0, 0.6178740579116035, 0.7862770812886818]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.1424116192625273, 1.193229634089421, 0.12]
          orientation: [0, 0, 0.6178740579116035, 0.7862770812886818]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.6873508241831141, 0.3737820839392488, 0.12]
          orientation: [0, 0, 0.6178740579116035, 0.7862770812886818]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.2842895975343451, 0.6102453810589453, 0.12]
          orientation: [0, 0, 0.6178740579116035, 0.7862770812886818]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2724696024602934, 0.7835058590143349, -0.35]
          orientation: [0, 0, 0.6178740579116035, 0.7862770812886818]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2724696024602934, 0.7835058590143349, 0.15]
          orientation: [0, 0, 0.6178740579116035, 0.7862770812886818]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2724696024602934, 0.7835058590143349, -0.09999999999999998]
          orientation: [0, 0, 0.6178740579116035, 0.7862770812886818]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2724696024602934, 0.7835058590143349, 0.4000000000000001]
          orientation: [0, 0, 0.6178740579116035, 0.7862770812886818]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2724696024602934, 0.7835058590143349, 0.6500000000000001]
          orientation: [0, 0, 0.6178740579116035, 0.7862770812886818]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2724696024602934, 0.7835058590143349, 0.9000000000000001]
          orientation: [0, 0, 0.6178740579116035, 0.7862770812886818]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.2724696024602934, 0.7835058590143349, 0.2000000000000001]
          orientation: [0, 0, 0.6178740579116035, 0.7862770812886818]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
robot_model_name: panda
name: ""