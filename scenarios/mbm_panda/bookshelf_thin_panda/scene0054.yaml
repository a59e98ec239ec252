world:
  collision_objects:
    - primitive_poses:
        - position: [-0.126127471522892, 1.068922699442358, -0.26]
          orientation: [0, 0, 0.699764514866641, 0.7143735883509793]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - primitive_poses:
        - position: [-0.06192914416296008, 0.7675320860103358, 0.74]
          orientation: [0, 0, 0.699764514866641, 0.7143735883509793]
      id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.04838398957432768, 0.7652526131850553, -0.26]
          orientation: [0, 0, 0.699764514866641, 0.7143735883509793]
      id: Can2
    - id: Can3
      primitive_poses:
        - position: [0.3879812609958106, 1.058299332619993, -0.01000000000000001]
          orientation: [0, 0, 0.699764514866641, 0.7143735883509793]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.33315685051449, 0.7593681642903625, -0.01000000000000001]
          orientation: [0, 0, 0.699764514866641, 0.7143735883509793]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.699764514866641, 0.7143735883509793]
          position: [-0.02225132615931856, 1.066776238340863, 0.24]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.699764514866641, 0.7143735883509793]
          position: [-0.2305273557950105, 0.7710159417289252, 0.24]
    - primitive_poses:
        - orientation: [0, 0, 0.699764514866641, 0.7143735883509793]
          position: [0.5041970643578062, 1.055897889050611, 0.49]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.460809878540459, 0.7567303858265311, 0.49]
          orientation: [0, 0, 0.699764514866641, 0.7143735883509793]
      id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can9
      primitive_poses:
        - position: [-0.3008879453748642, 1.072533890037555, 0.74]
          orientation: [0, 0, 0.699764514866641, 0.7143735883509793]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.699764514866641, 0.7143735883509793]
          position: [0.6184890765368406, 1.253578892161151, 0.12]
    - primitive_poses:
        - orientation: [0, 0, 0.699764514866641, 0.7143735883509793]
          position: [-0.3812974984350886, 1.27423813962806, 0.12]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - position: [0.6060935280566954, 0.6537069471779937, 0.12]
          orientation: [0, 0, 0.699764514866641, 0.7143735883509793]
      id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitive_poses:
        - position: [-0.3936930469152339, 0.6743661946449024, 0.12]
          orientation: [0, 0, 0.699764514866641, 0.7143735883509793]
      id: leg_fr
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_bottom
      primitive_poses:
        - orientation: [0, 0, 0.699764514866641, 0.7143735883509793]
          position: [0.1123980148108033, 0.9639725434030268, -0.35]
    - id: shelf_middle
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.699764514866641, 0.7143735883509793]
          position: [0.1123980148108033, 0.9639725434030268, 0.15]
    - primitive_poses:
        - position: [0.1123980148108033, 0.9639725434030268, -0.09999999999999998]
          orientation: [0, 0, 0.699764514866641, 0.7143735883509793]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.699764514866641, 0.7143735883509793]
          position: [0.1123980148108033, 0.9639725434030268, 0.4000000000000001]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.699764514866641, 0.7143735883509793]
          position: [0.1123980148108033, 0.9639725434030268, 0.6500000000000001]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.1123980148108033, 0.9639725434030268, 0.9000000000000001]
          orientation: [0, 0, 0.699764514866641, 0.7143735883509793]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.1123980148108033, 0.9639725434030268, 0.2000000000000001]
          orientation: [0, 0, 0.699764514866641, 0.7143735883509793]
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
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
name: ""