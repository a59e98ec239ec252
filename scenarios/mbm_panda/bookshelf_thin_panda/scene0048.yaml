robot_model_name: panda
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.03913660249155616, 0.9992338696948868]
          position: [0.8829668073698945, 0.3255971694275582, -0.26]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.03913660249155616, 0.9992338696948868]
          position: [0.5954963749924564, 0.1541403952905908, 0.74]
      id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5744314046060972, 0.4226427835681959, -0.26]
          orientation: [0, 0, 0.03913660249155616, 0.9992338696948868]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9151597959586958, -0.08474731069021141, -0.01000000000000001]
          orientation: [0, 0, 0.03913660249155616, 0.9992338696948868]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6191254227413989, -0.1470447303920443, -0.01000000000000001]
          orientation: [0, 0, 0.03913660249155616, 0.9992338696948868]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.875361465765497, 0.4225378414054372, 0.24]
          orientation: [0, 0, 0.03913660249155616, 0.9992338696948868]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5894316697881796, 0.2314435104472323, 0.24]
          orientation: [0, 0, 0.03913660249155616, 0.9992338696948868]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9149710565504965, -0.08234156404380634, 0.49]
          orientation: [0, 0, 0.03913660249155616, 0.9992338696948868]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6162803698589328, -0.1107805686245574, 0.49]
          orientation: [0, 0, 0.03913660249155616, 0.9992338696948868]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8894685307418346, 0.2427236490158376, 0.74]
          orientation: [0, 0, 0.03913660249155616, 0.9992338696948868]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.13769060673014, -0.3641005545529587, 0.12]
          orientation: [0, 0, 0.03913660249155616, 0.9992338696948868]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.059477369221444, 0.6328360981378771, 0.12]
          orientation: [0, 0, 0.03913660249155616, 0.9992338696948868]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.5395286151156389, -0.4110284970581766, 0.12]
          orientation: [0, 0, 0.03913660249155616, 0.9992338696948868]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.4613153776069425, 0.5859081556326593, 0.12]
          orientation: [0, 0, 0.03913660249155616, 0.9992338696948868]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7995029921685416, 0.1109038005398503, -0.35]
          orientation: [0, 0, 0.03913660249155616, 0.9992338696948868]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7995029921685416, 0.1109038005398503, 0.15]
          orientation: [0, 0, 0.03913660249155616, 0.9992338696948868]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7995029921685416, 0.1109038005398503, -0.09999999999999998]
          orientation: [0, 0, 0.03913660249155616, 0.9992338696948868]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7995029921685416, 0.1109038005398503, 0.4000000000000001]
          orientation: [0, 0, 0.03913660249155616, 0.9992338696948868]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7995029921685416, 0.1109038005398503, 0.6500000000000001]
          orientation: [0, 0, 0.03913660249155616, 0.9992338696948868]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7995029921685416, 0.1109038005398503, 0.9000000000000001]
          orientation: [0, 0, 0.03913660249155616, 0.9992338696948868]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.7995029921685416, 0.1109038005398503, 0.2000000000000001]
          orientation: [0, 0, 0.03913660249155616, 0.9992338696948868]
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
robot_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world