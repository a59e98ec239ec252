robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - position: [0.7612293553889562, -0.4519259863890878, -0.26]
          orientation: [0, 0, -0.3197332168253811, 0.9475076094989917]
    - id: Can10
      primitive_poses:
        - position: [0.6190509752665502, -0.1434733816903185, 0.74]
          orientation: [0, 0, -0.3197332168253811, 0.9475076094989917]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, -0.3197332168253811, 0.9475076094989917]
          position: [0.7465151629970355, 0.02388615929595805, -0.26]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5237438867204213, -0.7637426600364019, -0.01000000000000001]
          orientation: [0, 0, -0.3197332168253811, 0.9475076094989917]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2375636747305545, -0.6443634014407691, -0.01000000000000001]
          orientation: [0, 0, -0.3197332168253811, 0.9475076094989917]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9400196349508433, -0.2171756643334988, 0.24]
          orientation: [0, 0, -0.3197332168253811, 0.9475076094989917]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5965212755283416, -0.1730547117398052, 0.24]
          orientation: [0, 0, -0.3197332168253811, 0.9475076094989917]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5797778690728382, -0.6901704533397067, 0.49]
          orientation: [0, 0, -0.3197332168253811, 0.9475076094989917]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4157183617224348, -0.410447607754792, 0.49]
          orientation: [0, 0, -0.3197332168253811, 0.9475076094989917]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.908628583148007, -0.2583918844682671, 0.74]
          orientation: [0, 0, -0.3197332168253811, 0.9475076094989917]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.5754062154875172, -1.025998250391695, 0.12]
          orientation: [0, 0, -0.3197332168253811, 0.9475076094989917]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.181305527390796, -0.230456910274707, 0.12]
          orientation: [0, 0, -0.3197332168253811, 0.9475076094989917]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.0980814114173246, -0.6624586632497271, 0.12]
          orientation: [0, 0, -0.3197332168253811, 0.9475076094989917]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7039807233206039, 0.1330826768672606, 0.12]
          orientation: [0, 0, -0.3197332168253811, 0.9475076094989917]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6396934694040606, -0.446457786762217, -0.35]
          orientation: [0, 0, -0.3197332168253811, 0.9475076094989917]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6396934694040606, -0.446457786762217, 0.15]
          orientation: [0, 0, -0.3197332168253811, 0.9475076094989917]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.3197332168253811, 0.9475076094989917]
          position: [0.6396934694040606, -0.446457786762217, -0.09999999999999998]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6396934694040606, -0.446457786762217, 0.4000000000000001]
          orientation: [0, 0, -0.3197332168253811, 0.9475076094989917]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6396934694040606, -0.446457786762217, 0.6500000000000001]
          orientation: [0, 0, -0.3197332168253811, 0.9475076094989917]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6396934694040606, -0.446457786762217, 0.9000000000000001]
          orientation: [0, 0, -0.3197332168253811, 0.9475076094989917]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.6396934694040606, -0.446457786762217, 0.2000000000000001]
          orientation: [0, 0, -0.3197332168253811, 0.9475076094989917]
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
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
name: ""