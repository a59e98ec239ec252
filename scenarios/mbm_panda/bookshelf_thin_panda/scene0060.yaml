fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.05945589341611385, 0.9982309335710308]
          position: [1.022509379532193, 0.1085932422884741, -0.26]
    - primitive_poses:
        - orientation: [0, 0, -0.05945589341611385, 0.9982309335710308]
          position: [0.7470719818680003, 0.3319262541838159, 0.74]
      id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.05945589341611385, 0.9982309335710308]
          position: [0.7257614297233358, 0.1536648172767038, -0.26]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
    - primitive_poses:
        - position: [0.9563326214703175, -0.4449712032445746, -0.01000000000000001]
          orientation: [0, 0, -0.05945589341611385, 0.9982309335710308]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.6695094635849943, -0.3168793640565601, -0.01000000000000001]
          orientation: [0, 0, -0.05945589341611385, 0.9982309335710308]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.05945589341611385, 0.9982309335710308]
          position: [1.017433872382834, 0.06613694217315429, 0.24]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.724963925447431, 0.1469937438480437, 0.24]
          orientation: [0, 0, -0.05945589341611385, 0.9982309335710308]
    - id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.9897052560893964, -0.1658112002475381, 0.49]
          orientation: [0, 0, -0.05945589341611385, 0.9982309335710308]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6759855969982933, -0.2627069127742093, 0.49]
          orientation: [0, 0, -0.05945589341611385, 0.9982309335710308]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.024953084005166, 0.1290346774878683, 0.74]
          orientation: [0, 0, -0.05945589341611385, 0.9982309335710308]
    - primitive_poses:
        - orientation: [0, 0, -0.05945589341611385, 0.9982309335710308]
          position: [1.138001515387418, -0.6102220122914803, 0.12]
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.256702939369552, 0.3827079811847031, 0.12]
          orientation: [0, 0, -0.05945589341611385, 0.9982309335710308]
    - id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.5422435193017082, -0.5390011579021999, 0.12]
          orientation: [0, 0, -0.05945589341611385, 0.9982309335710308]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.6609449432838422, 0.4539288355739834, 0.12]
          orientation: [0, 0, -0.05945589341611385, 0.9982309335710308]
    - primitive_poses:
        - position: [0.8994732293356302, -0.07814658835874845, -0.35]
          orientation: [0, 0, -0.05945589341611385, 0.9982309335710308]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, -0.05945589341611385, 0.9982309335710308]
          position: [0.8994732293356302, -0.07814658835874845, 0.15]
      id: shelf_middle
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [0.8994732293356302, -0.07814658835874845, -0.09999999999999998]
          orientation: [0, 0, -0.05945589341611385, 0.9982309335710308]
      id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8994732293356302, -0.07814658835874845, 0.4000000000000001]
          orientation: [0, 0, -0.05945589341611385, 0.9982309335710308]
    - primitive_poses:
        - position: [0.8994732293356302, -0.07814658835874845, 0.6500000000000001]
          orientation: [0, 0, -0.05945589341611385, 0.9982309335710308]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_top_top
      primitive_poses:
        - orientation: [0, 0, -0.05945589341611385, 0.9982309335710308]
          position: [0.8994732293356302, -0.07814658835874845, 0.9000000000000001]
    - primitive_poses:
        - position: [0.8994732293356302, -0.07814658835874845, 0.2000000000000001]
          orientation: [0, 0, -0.05945589341611385, 0.9982309335710308]
      id: shelf_vert
      primitives:
        - dimensions: [0.62, 0.04, 1.4]
          type: box