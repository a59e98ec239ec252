robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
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
world:
  collision_objects:
    - primitive_poses:
        - position: [1.109706428576306, -0.02678905525542055, -0.26]
          orientation: [0, 0, -0.1665436858646295, 0.9860340768445194]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can10
      primitive_poses:
        - position: [0.766332494937272, -0.1008545747896157, 0.74]
          orientation: [0, 0, -0.1665436858646295, 0.9860340768445194]
    - id: Can2
      primitive_poses:
        - position: [0.7686885429384437, -0.09407896878411194, -0.26]
          orientation: [0, 0, -0.1665436858646295, 0.9860340768445194]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can3
      primitive_poses:
        - position: [0.8487622681309021, -0.7772214826659644, -0.01000000000000001]
          orientation: [0, 0, -0.1665436858646295, 0.9860340768445194]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6381515440244988, -0.4694818779531591, -0.01000000000000001]
          orientation: [0, 0, -0.1665436858646295, 0.9860340768445194]
    - primitive_poses:
        - orientation: [0, 0, -0.1665436858646295, 0.9860340768445194]
          position: [1.112940693575887, -0.01748784180660577, 0.24]
      id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.8183886251609914, 0.04885028198397924, 0.24]
          orientation: [0, 0, -0.1665436858646295, 0.9860340768445194]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.1665436858646295, 0.9860340768445194]
          position: [0.9097166758284416, -0.601926645441941, 0.49]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.1665436858646295, 0.9860340768445194]
          position: [0.5866611164358936, -0.6175598671205327, 0.49]
    - id: Can9
      primitive_poses:
        - orientation: [0, 0, -0.1665436858646295, 0.9860340768445194]
          position: [1.136753837878677, 0.05099483913523926, 0.74]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.1665436858646295, 0.9860340768445194]
          position: [1.018178674810453, -0.8989553731007414, 0.12]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_bl
    - primitive_poses:
        - orientation: [0, 0, -0.1665436858646295, 0.9860340768445194]
          position: [1.34661417390208, 0.04557102829650576, 0.12]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_br
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, -0.1665436858646295, 0.9860340768445194]
          position: [0.4514628339721044, -0.7018940736457651, 0.12]
      id: leg_fl
    - id: leg_fr
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.7798983330637316, 0.2426323277514821, 0.12]
          orientation: [0, 0, -0.1665436858646295, 0.9860340768445194]
    - primitive_poses:
        - orientation: [0, 0, -0.1665436858646295, 0.9860340768445194]
          position: [0.8990385039370923, -0.3281615226746297, -0.35]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.8990385039370923, -0.3281615226746297, 0.15]
          orientation: [0, 0, -0.1665436858646295, 0.9860340768445194]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.1665436858646295, 0.9860340768445194]
          position: [0.8990385039370923, -0.3281615226746297, -0.09999999999999998]
    - primitive_poses:
        - position: [0.8990385039370923, -0.3281615226746297, 0.4000000000000001]
          orientation: [0, 0, -0.1665436858646295, 0.9860340768445194]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.1665436858646295, 0.9860340768445194]
          position: [0.8990385039370923, -0.3281615226746297, 0.6500000000000001]
    - primitive_poses:
        - position: [0.8990385039370923, -0.3281615226746297, 0.9000000000000001]
          orientation: [0, 0, -0.1665436858646295, 0.9860340768445194]
      id: shelf_top_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      id: shelf_vert
      primitive_poses:
        - orientation: [0, 0, -0.1665436858646295, 0.9860340768445194]
          position: [0.8990385039370923, -0.3281615226746297, 0.2000000000000001]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_model_name: panda