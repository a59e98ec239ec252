robot_model_name: panda
name: ""
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.1719235120995614, 0.9851103014319523]
          position: [0.7619160739417109, 0.8119513365020855, -0.26]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.1719235120995614, 0.9851103014319523]
          position: [0.4858768888726793, 0.6930386154760872, 0.74]
      id: Can10
    - primitive_poses:
        - position: [0.5901020862945946, 0.4035316871373342, -0.26]
          orientation: [0, 0, 0.1719235120995614, 0.9851103014319523]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9312445587769409, 0.3416066335176729, -0.01000000000000001]
          orientation: [0, 0, 0.1719235120995614, 0.9851103014319523]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7404093051145753, -0.01397753619912818, -0.01000000000000001]
          orientation: [0, 0, 0.1719235120995614, 0.9851103014319523]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7645381383141755, 0.8046680132639845, 0.24]
          orientation: [0, 0, 0.1719235120995614, 0.9851103014319523]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5634297633659583, 0.4776195514324721, 0.24]
          orientation: [0, 0, 0.1719235120995614, 0.9851103014319523]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9633339111504284, 0.2524718554810248, 0.49]
          orientation: [0, 0, 0.1719235120995614, 0.9851103014319523]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6748894113590476, 0.1680174482714483, 0.49]
          orientation: [0, 0, 0.1719235120995614, 0.9851103014319523]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7719229437658294, 0.7841551968283107, 0.74]
          orientation: [0, 0, 0.1719235120995614, 0.9851103014319523]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.269309991164812, -0.006994090778634054, 0.12]
          orientation: [0, 0, 0.1719235120995614, 0.9851103014319523]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.9305827455095345, 0.9338905211960699, 0.12]
          orientation: [0, 0, 0.1719235120995614, 0.9851103014319523]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7047792239799898, -0.2102304381718006, 0.12]
          orientation: [0, 0, 0.1719235120995614, 0.9851103014319523]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.3660519783247121, 0.7306541738029032, 0.12]
          orientation: [0, 0, 0.1719235120995614, 0.9851103014319523]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8176809847447621, 0.3618300415121346, -0.35]
          orientation: [0, 0, 0.1719235120995614, 0.9851103014319523]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8176809847447621, 0.3618300415121346, 0.15]
          orientation: [0, 0, 0.1719235120995614, 0.9851103014319523]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8176809847447621, 0.3618300415121346, -0.09999999999999998]
          orientation: [0, 0, 0.1719235120995614, 0.9851103014319523]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8176809847447621, 0.3618300415121346, 0.4000000000000001]
          orientation: [0, 0, 0.1719235120995614, 0.9851103014319523]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8176809847447621, 0.3618300415121346, 0.6500000000000001]
          orientation: [0, 0, 0.1719235120995614, 0.9851103014319523]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8176809847447621, 0.3618300415121346, 0.9000000000000001]
          orientation: [0, 0, 0.1719235120995614, 0.9851103014319523]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.8176809847447621, 0.3618300415121346, 0.2000000000000001]
          orientation: [0, 0, 0.1719235120995614, 0.9851103014319523]
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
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