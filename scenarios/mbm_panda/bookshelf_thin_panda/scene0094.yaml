fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
world:
  collision_objects:
    - primitive_poses:
        - position: [0.9918269310957393, -0.1059208422382347, -0.26]
          orientation: [0, 0, -0.2557336491580942, 0.9667472786040232]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.728580474320176, 0.03804646826028787, 0.74]
          orientation: [0, 0, -0.2557336491580942, 0.9667472786040232]
      id: Can10
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      primitive_poses:
        - position: [0.6536426819694975, -0.09368516706059821, -0.26]
          orientation: [0, 0, -0.2557336491580942, 0.9667472786040232]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7249740222713364, -0.5750161940878356, -0.01000000000000001]
          orientation: [0, 0, -0.2557336491580942, 0.9667472786040232]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3726965735276567, -0.5875546705668296, -0.01000000000000001]
          orientation: [0, 0, -0.2557336491580942, 0.9667472786040232]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.899840622435227, -0.2676217208853668, 0.24]
          orientation: [0, 0, -0.2557336491580942, 0.9667472786040232]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6033076551107347, -0.1821680966216465, 0.24]
          orientation: [0, 0, -0.2557336491580942, 0.9667472786040232]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6409032135710638, -0.7228025748369612, 0.49]
          orientation: [0, 0, -0.2557336491580942, 0.9667472786040232]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4598019288852596, -0.4344339213890615, 0.49]
          orientation: [0, 0, -0.2557336491580942, 0.9667472786040232]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8537153806281317, -0.34870435412316, 0.74]
          orientation: [0, 0, -0.2557336491580942, 0.9667472786040232]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7112939962963705, -1.00354600475938, 0.12]
          orientation: [0, 0, -0.2557336491580942, 0.9667472786040232]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.205753615038498, -0.1343454033828106, 0.12]
          orientation: [0, 0, -0.2557336491580942, 0.9667472786040232]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.1897736354704286, -0.7068702335141038, 0.12]
          orientation: [0, 0, -0.2557336491580942, 0.9667472786040232]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.684233254212556, 0.1623303678624658, 0.12]
          orientation: [0, 0, -0.2557336491580942, 0.9667472786040232]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6977636252544632, -0.4206078184484572, -0.35]
          orientation: [0, 0, -0.2557336491580942, 0.9667472786040232]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6977636252544632, -0.4206078184484572, 0.15]
          orientation: [0, 0, -0.2557336491580942, 0.9667472786040232]
    - primitive_poses:
        - position: [0.6977636252544632, -0.4206078184484572, -0.09999999999999998]
          orientation: [0, 0, -0.2557336491580942, 0.9667472786040232]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6977636252544632, -0.4206078184484572, 0.4000000000000001]
          orientation: [0, 0, -0.2557336491580942, 0.9667472786040232]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6977636252544632, -0.4206078184484572, 0.6500000000000001]
          orientation: [0, 0, -0.2557336491580942, 0.9667472786040232]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6977636252544632, -0.4206078184484572, 0.9000000000000001]
          orientation: [0, 0, -0.2557336491580942, 0.9667472786040232]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.6977636252544632, -0.4206078184484572, 0.2000000000000001]
          orientation: [0, 0, -0.2557336491580942, 0.9667472786040232]
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
robot_model_name: panda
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