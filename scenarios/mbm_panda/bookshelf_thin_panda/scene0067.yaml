robot_model_name: panda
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
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.6573627562961813, 0.7535742874028328]
          position: [0.3703304723577071, -0.8701236762423835, -0.26]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.341611153654815, -0.5712557598830142, 0.74]
          orientation: [0, 0, -0.6573627562961813, 0.7535742874028328]
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.6573627562961813, 0.7535742874028328]
          position: [0.3722680027248482, -0.5670552586596498, -0.26]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.08145042657520349, -0.9097050755878601, -0.01000000000000001]
          orientation: [0, 0, -0.6573627562961813, 0.7535742874028328]
    - primitive_poses:
        - position: [0.01120191962724094, -0.6165273528172137, -0.01000000000000001]
          orientation: [0, 0, -0.6573627562961813, 0.7535742874028328]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.2421071568392486, -0.8876924156933538, 0.24]
          orientation: [0, 0, -0.6573627562961813, 0.7535742874028328]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2658608296510683, -0.5816348216033207, 0.24]
          orientation: [0, 0, -0.6573627562961813, 0.7535742874028328]
      id: Can6
    - primitive_poses:
        - position: [-0.2169256033740787, -0.95058758363562, 0.49]
          orientation: [0, 0, -0.6573627562961813, 0.7535742874028328]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.006100366941215477, -0.6188980555509414, 0.49]
          orientation: [0, 0, -0.6573627562961813, 0.7535742874028328]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.6573627562961813, 0.7535742874028328]
          position: [0.5232654206759535, -0.8491690296628066, 0.74]
    - primitive_poses:
        - position: [-0.2914489574678394, -1.162667158955127, 0.12]
          orientation: [0, 0, -0.6573627562961813, 0.7535742874028328]
      id: leg_bl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: leg_br
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.6573627562961813, 0.7535742874028328]
          position: [0.6992943838142744, -1.026918745685752, 0.12]
    - primitive_poses:
        - position: [-0.3728980054294643, -0.5682211541858584, 0.12]
          orientation: [0, 0, -0.6573627562961813, 0.7535742874028328]
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.6573627562961813, 0.7535742874028328]
          position: [0.6178453358526496, -0.4324727409164834, 0.12]
      id: leg_fr
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_bottom
      primitive_poses:
        - position: [0.1631981891924051, -0.7975699499358051, -0.35]
          orientation: [0, 0, -0.6573627562961813, 0.7535742874028328]
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.6573627562961813, 0.7535742874028328]
          position: [0.1631981891924051, -0.7975699499358051, 0.15]
      id: shelf_middle
    - id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.1631981891924051, -0.7975699499358051, -0.09999999999999998]
          orientation: [0, 0, -0.6573627562961813, 0.7535742874028328]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.6573627562961813, 0.7535742874028328]
          position: [0.1631981891924051, -0.7975699499358051, 0.4000000000000001]
    - primitive_poses:
        - position: [0.1631981891924051, -0.7975699499358051, 0.6500000000000001]
          orientation: [0, 0, -0.6573627562961813, 0.7535742874028328]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, -0.6573627562961813, 0.7535742874028328]
          position: [0.1631981891924051, -0.7975699499358051, 0.9000000000000001]
      id: shelf_top_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [0.1631981891924051, -0.7975699499358051, 0.2000000000000001]
          orientation: [0, 0, -0.6573627562961813, 0.7535742874028328]
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]