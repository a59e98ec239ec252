world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.565612477677651, 0.8246711617944141]
          position: [0.6475365379041118, -0.8162273258088427, -0.26]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.565612477677651, 0.8246711617944141]
          position: [0.5213095986913612, -0.5433785970339394, 0.74]
      id: Can10
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3978777647443124, -0.5910325535248034, -0.26]
          orientation: [0, 0, -0.565612477677651, 0.8246711617944141]
      id: Can2
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.565612477677651, 0.8246711617944141]
          position: [-0.03158223502155902, -1.078418167686896, -0.01000000000000001]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.217710441818267, -0.8286958262296934, -0.01000000000000001]
          orientation: [0, 0, -0.565612477677651, 0.8246711617944141]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5059511701804191, -0.8708899094997103, 0.24]
          orientation: [0, 0, -0.565612477677651, 0.8246711617944141]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4575624886494458, -0.5679897683275537, 0.24]
          orientation: [0, 0, -0.565612477677651, 0.8246711617944141]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.03027043337013992, -1.077911713745297, 0.49]
          orientation: [0, 0, -0.565612477677651, 0.8246711617944141]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.05068888789907815, -0.7250735306554872, 0.49]
          orientation: [0, 0, -0.565612477677651, 0.8246711617944141]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6406848310625411, -0.8188725991494012, 0.74]
          orientation: [0, 0, -0.565612477677651, 0.8246711617944141]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.0963775476507045, -1.317821894412712, 0.12]
          orientation: [0, 0, -0.565612477677651, 0.8246711617944141]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.8365110505329866, -0.9576568442220148, 0.12]
          orientation: [0, 0, -0.565612477677651, 0.8246711617944141]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.3124765777651232, -0.7580887355024979, 0.12]
          orientation: [0, 0, -0.565612477677651, 0.8246711617944141]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.6204120204185678, -0.3979236853118001, 0.12]
          orientation: [0, 0, -0.565612477677651, 0.8246711617944141]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2620172363839317, -0.8578727898622565, -0.35]
          orientation: [0, 0, -0.565612477677651, 0.8246711617944141]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2620172363839317, -0.8578727898622565, 0.15]
          orientation: [0, 0, -0.565612477677651, 0.8246711617944141]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2620172363839317, -0.8578727898622565, -0.09999999999999998]
          orientation: [0, 0, -0.565612477677651, 0.8246711617944141]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2620172363839317, -0.8578727898622565, 0.4000000000000001]
          orientation: [0, 0, -0.565612477677651, 0.8246711617944141]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2620172363839317, -0.8578727898622565, 0.6500000000000001]
          orientation: [0, 0, -0.565612477677651, 0.8246711617944141]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2620172363839317, -0.8578727898622565, 0.9000000000000001]
          orientation: [0, 0, -0.565612477677651, 0.8246711617944141]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.2620172363839317, -0.8578727898622565, 0.2000000000000001]
          orientation: [0, 0, -0.565612477677651, 0.8246711617944141]
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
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
robot_model_name: panda
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world