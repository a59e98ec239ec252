robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""
world:
  collision_objects:
    - primitive_poses:
        - position: [0.7788235318809618, -0.6382081706009739, -0.26]
          orientation: [0, 0, -0.474339219729658, 0.8803421520217349]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, -0.474339219729658, 0.8803421520217349]
          position: [0.3670376751810056, -0.5501822375119115, 0.74]
      id: Can10
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, -0.474339219729658, 0.8803421520217349]
          position: [0.4730749943419862, -0.480350227794762, -0.26]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2304298436176644, -0.9993586944980162, -0.01000000000000001]
          orientation: [0, 0, -0.474339219729658, 0.8803421520217349]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.1995833773364302, -0.6604610548828793, -0.01000000000000001]
          orientation: [0, 0, -0.474339219729658, 0.8803421520217349]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7574653852890427, -0.6522738062861132, 0.24]
          orientation: [0, 0, -0.474339219729658, 0.8803421520217349]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4618153676338193, -0.4877653752911118, 0.24]
          orientation: [0, 0, -0.474339219729658, 0.8803421520217349]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.1039531969834511, -1.082651241750596, 0.49]
          orientation: [0, 0, -0.474339219729658, 0.8803421520217349]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.07852897308643589, -0.8436149153431258, 0.49]
          orientation: [0, 0, -0.474339219729658, 0.8803421520217349]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7797079773175077, -0.637625709606978, 0.74]
          orientation: [0, 0, -0.474339219729658, 0.8803421520217349]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.1483698118880173, -1.292874811760405, 0.12]
          orientation: [0, 0, -0.4743392197296579, 0.8803421520217348]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.9835314308582526, -0.7428702025078859, 0.12]
          orientation: [0, 0, -0.4743392197296579, 0.8803421520217348]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.1816329536634939, -0.7917778403782634, 0.12]
          orientation: [0, 0, -0.4743392197296579, 0.8803421520217348]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.6535286653067414, -0.2417732311257447, 0.12]
          orientation: [0, 0, -0.4743392197296579, 0.8803421520217348]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4009492385973794, -0.7673240214430747, -0.35]
          orientation: [0, 0, -0.4743392197296579, 0.8803421520217348]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4009492385973794, -0.7673240214430747, 0.15]
          orientation: [0, 0, -0.4743392197296579, 0.8803421520217348]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4009492385973794, -0.7673240214430747, -0.09999999999999998]
          orientation: [0, 0, -0.4743392197296579, 0.8803421520217348]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4009492385973794, -0.7673240214430747, 0.4000000000000001]
          orientation: [0, 0, -0.4743392197296579, 0.8803421520217348]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4009492385973794, -0.7673240214430747, 0.6500000000000001]
          orientation: [0, 0, -0.4743392197296579, 0.8803421520217348]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4009492385973794, -0.7673240214430747, 0.9000000000000001]
          orientation: [0, 0, -0.4743392197296579, 0.8803421520217348]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.4009492385973794, -0.7673240214430747, 0.2000000000000001]
          orientation: [0, 0, -0.4743392197296579, 0.8803421520217348]
robot_model_name: panda