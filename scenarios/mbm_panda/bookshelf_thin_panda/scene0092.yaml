fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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
name: ""
robot_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
robot_model_name: panda
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.2327290303806422, 0.9725416178334406]
          position: [0.7349897869758091, 0.7633763437683319, -0.26]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.5793083454274391, 0.4073107052052141, 0.74]
          orientation: [0, 0, 0.2327290303806422, 0.9725416178334406]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can10
    - primitive_poses:
        - position: [0.5940194662085295, 0.3783330455741497, -0.26]
          orientation: [0, 0, 0.2327290303806422, 0.9725416178334406]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.012364496798223, 0.2170094114927988, -0.01000000000000001]
          orientation: [0, 0, 0.2327290303806422, 0.9725416178334406]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6798462209796948, 0.2092732897604035, -0.01000000000000001]
          orientation: [0, 0, 0.2327290303806422, 0.9725416178334406]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7018187133624054, 0.8287160344057536, 0.24]
          orientation: [0, 0, 0.2327290303806422, 0.9725416178334406]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5506500615069442, 0.4637611965998582, 0.24]
          orientation: [0, 0, 0.2327290303806422, 0.9725416178334406]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9908824025733374, 0.259324393734761, 0.49]
          orientation: [0, 0, 0.2327290303806422, 0.9725416178334406]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6978367030365002, 0.1738360125197064, 0.49]
          orientation: [0, 0, 0.2327290303806422, 0.9725416178334406]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7564459173439174, 0.7211125045912391, 0.74]
          orientation: [0, 0, 0.2327290303806422, 0.9725416178334406]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.299786537850093, 0.09266725719244683, 0.12]
          orientation: [0, 0, 0.2327290303806422, 0.9725416178334406]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.8471092024036979, 0.9843416540286191, 0.12]
          orientation: [0, 0, 0.2327290303806422, 0.9725416178334406]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7647818997483902, -0.1789391440753905, 0.12]
          orientation: [0, 0, 0.2327290303806422, 0.9725416178334406]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.3121045643019946, 0.7127352527607818, 0.12]
          orientation: [0, 0, 0.2327290303806422, 0.9725416178334406]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8059455510760442, 0.4027012549766144, -0.35]
          orientation: [0, 0, 0.2327290303806422, 0.9725416178334406]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8059455510760442, 0.4027012549766144, 0.15]
          orientation: [0, 0, 0.2327290303806422, 0.9725416178334406]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8059455510760442, 0.4027012549766144, -0.09999999999999998]
          orientation: [0, 0, 0.2327290303806422, 0.9725416178334406]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8059455510760442, 0.4027012549766144, 0.4000000000000001]
          orientation: [0, 0, 0.2327290303806422, 0.9725416178334406]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8059455510760442, 0.4027012549766144, 0.6500000000000001]
          orientation: [0, 0, 0.2327290303806422, 0.9725416178334406]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8059455510760442, 0.4027012549766144, 0.9000000000000001]
          orientation: [0, 0, 0.2327290303806422, 0.9725416178334406]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.8059455510760442, 0.4027012549766144, 0.2000000000000001]
          orientation: [0, 0, 0.2327290303806422, 0.9725416178334406]