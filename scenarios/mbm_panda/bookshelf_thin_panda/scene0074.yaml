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
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - position: [-0.1048169855667189, 1.116252988447395, -0.26]
          orientation: [0, 0, 0.5707438771405623, 0.82112814268332]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.05827312095820122, 0.7355483809449467, 0.74]
          orientation: [0, 0, 0.5707438771405623, 0.82112814268332]
      id: Can10
    - primitive_poses:
        - position: [0.08084910742366699, 0.7271543439199963, -0.26]
          orientation: [0, 0, 0.5707438771405623, 0.82112814268332]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4535665401014204, 0.9086389381931358, -0.01000000000000001]
          orientation: [0, 0, 0.5707438771405623, 0.82112814268332]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6053859764171574, 0.5321249082841233, -0.01000000000000001]
          orientation: [0, 0, 0.5707438771405623, 0.82112814268332]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.1257937803835453, 1.124052425810921, 0.24]
          orientation: [0, 0, 0.5707438771405623, 0.82112814268332]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.1552814181662295, 0.8149506569428873, 0.24]
          orientation: [0, 0, 0.5707438771405623, 0.82112814268332]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6813432205357161, 0.8239486903534465, 0.49]
          orientation: [0, 0, 0.5707438771405623, 0.82112814268332]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4087766884055693, 0.6052267258079296, 0.49]
          orientation: [0, 0, 0.5707438771405623, 0.82112814268332]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.1063830068047551, 1.037726162682893, 0.74]
          orientation: [0, 0, 0.5707438771405623, 0.82112814268332]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.8298742686734888, 0.982100066693086, 0.12]
          orientation: [0, 0, 0.5707438771405623, 0.82112814268332]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.1074334508951251, 1.330602920106203, 0.12]
          orientation: [0, 0, 0.5707438771405623, 0.82112814268332]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.6207725566256183, 0.4197154349519177, 0.12]
          orientation: [0, 0, 0.5707438771405623, 0.82112814268332]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.3165351629429956, 0.7682182883650351, 0.12]
          orientation: [0, 0, 0.5707438771405623, 0.82112814268332]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2566695528652466, 0.8751591775290606, -0.35]
          orientation: [0, 0, 0.5707438771405623, 0.82112814268332]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2566695528652466, 0.8751591775290606, 0.15]
          orientation: [0, 0, 0.5707438771405623, 0.82112814268332]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2566695528652466, 0.8751591775290606, -0.09999999999999998]
          orientation: [0, 0, 0.5707438771405623, 0.82112814268332]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2566695528652466, 0.8751591775290606, 0.4000000000000001]
          orientation: [0, 0, 0.5707438771405623, 0.82112814268332]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2566695528652466, 0.8751591775290606, 0.6500000000000001]
          orientation: [0, 0, 0.5707438771405623, 0.82112814268332]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2566695528652466, 0.8751591775290606, 0.9000000000000001]
          orientation: [0, 0, 0.5707438771405623, 0.82112814268332]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.2566695528652466, 0.8751591775290606, 0.2000000000000001]
          orientation: [0, 0, 0.5707438771405623, 0.82112814268332]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_model_name: panda