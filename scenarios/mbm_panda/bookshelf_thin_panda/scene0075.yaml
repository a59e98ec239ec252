robot_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: panda
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - position: [0.9051013708505745, -0.3148252325816229, -0.26]
          orientation: [0, 0, -0.2707115286445027, 0.9626605155811454]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.2707115286445027, 0.9626605155811454]
          position: [0.5899788586363415, -0.2552234827893426, 0.74]
      id: Can10
    - primitive_poses:
        - orientation: [0, 0, -0.2707115286445027, 0.9626605155811454]
          position: [0.6000654833928869, -0.2387075108383629, -0.26]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.7027832882600608, -0.6461035202043024, -0.01000000000000001]
          orientation: [0, 0, -0.2707115286445027, 0.9626605155811454]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.4735855139467354, -0.4458074752122569, -0.01000000000000001]
          orientation: [0, 0, -0.2707115286445027, 0.9626605155811454]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.2707115286445027, 0.9626605155811454]
          position: [0.8861582219499836, -0.345842993572718, 0.24]
    - primitive_poses:
        - position: [0.7356768277335706, -0.01665571319297691, 0.24]
          orientation: [0, 0, -0.2707115286445027, 0.9626605155811454]
      id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.6091855114374911, -0.7993617501857904, 0.49]
          orientation: [0, 0, -0.2707115286445027, 0.9626605155811454]
    - id: Can8
      primitive_poses:
        - orientation: [0, 0, -0.2707115286445027, 0.9626605155811454]
          position: [0.409796652466983, -0.5502561954148055, 0.49]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.2707115286445027, 0.9626605155811454]
          position: [0.8786356664551752, -0.3581605248134156, 0.74]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.7213097203771897, -0.999493092176748, 0.12]
          orientation: [0, 0, -0.2707115286445027, 0.9626605155811454]
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - orientation: [0, 0, -0.2707115286445027, 0.9626605155811454]
          position: [1.242516319854543, -0.1460625556588346, 0.12]
      id: leg_br
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.2707115286445027, 0.9626605155811454]
          position: [0.2092513984664417, -0.6867691324903358, 0.12]
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, -0.2707115286445027, 0.9626605155811454]
          position: [0.7304579979437955, 0.1666614040275777, 0.12]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.2707115286445027, 0.9626605155811454]
          position: [0.7258838591604927, -0.4164158440745852, -0.35]
    - primitive_poses:
        - position: [0.7258838591604927, -0.4164158440745852, 0.15]
          orientation: [0, 0, -0.2707115286445027, 0.9626605155811454]
      id: shelf_middle
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.2707115286445027, 0.9626605155811454]
          position: [0.7258838591604927, -0.4164158440745852, -0.09999999999999998]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_middle_bottom
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7258838591604927, -0.4164158440745852, 0.4000000000000001]
          orientation: [0, 0, -0.2707115286445027, 0.9626605155811454]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_top
      primitive_poses:
        - orientation: [0, 0, -0.2707115286445027, 0.9626605155811454]
          position: [0.7258838591604927, -0.4164158440745852, 0.6500000000000001]
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.7258838591604927, -0.4164158440745852, 0.9000000000000001]
          orientation: [0, 0, -0.2707115286445027, 0.9626605155811454]
      id: shelf_top_top
    - primitive_poses:
        - orientation: [0, 0, -0.2707115286445027, 0.9626605155811454]
          position: [0.7258838591604927, -0.4164158440745852, 0.2000000000000001]
      id: shelf_vert
      primitives:
        - dimensions: [0.62, 0.04, 1.4]
          type: box