fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_model_name: panda
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3099405854853957, 0.9629071508712456, -0.26]
          orientation: [0, 0, 0.469186392322971, 0.8830991616228355]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can10
      primitive_poses:
        - orientation: [0, 0, 0.469186392322971, 0.8830991616228355]
          position: [0.1202308572170175, 0.7290231565769418, 0.74]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2405582801066743, 0.6477481576227232, -0.26]
          orientation: [0, 0, 0.469186392322971, 0.8830991616228355]
      id: Can2
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5326950038990116, 0.8124479729977496, -0.01000000000000001]
          orientation: [0, 0, 0.469186392322971, 0.8830991616228355]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5108546970404092, 0.4651767996059902, -0.01000000000000001]
          orientation: [0, 0, 0.469186392322971, 0.8830991616228355]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.1896014776548281, 1.044190042403378, 0.24]
          orientation: [0, 0, 0.469186392322971, 0.8830991616228355]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.04810022495288233, 0.7777436969246787, 0.24]
          orientation: [0, 0, 0.469186392322971, 0.8830991616228355]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8164573998078859, 0.6207810372578436, 0.49]
          orientation: [0, 0, 0.469186392322971, 0.8830991616228355]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5997949460033835, 0.4051022258483315, 0.49]
          orientation: [0, 0, 0.469186392322971, 0.8830991616228355]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3649052123821269, 0.9257813661891666, 0.74]
          orientation: [0, 0, 0.469186392322971, 0.8830991616228355]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.006827892303631, 0.7335443259505389, 0.12]
          orientation: [0, 0, 0.469186392322971, 0.8830991616228355]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.178151672893114, 1.293272584468449, 0.12]
          orientation: [0, 0, 0.469186392322971, 0.8830991616228355]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.6709909371928852, 0.2363385943042287, 0.12]
          orientation: [0, 0, 0.469186392322971, 0.8830991616228355]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.157685282217632, 0.7960668528221387, 0.12]
          orientation: [0, 0, 0.469186392322971, 0.8830991616228355]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4245713050429997, 0.7648055893863389, -0.35]
          orientation: [0, 0, 0.469186392322971, 0.8830991616228355]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4245713050429997, 0.7648055893863389, 0.15]
          orientation: [0, 0, 0.469186392322971, 0.8830991616228355]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4245713050429997, 0.7648055893863389, -0.09999999999999998]
          orientation: [0, 0, 0.469186392322971, 0.8830991616228355]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4245713050429997, 0.7648055893863389, 0.4000000000000001]
          orientation: [0, 0, 0.469186392322971, 0.8830991616228355]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4245713050429997, 0.7648055893863389, 0.6500000000000001]
          orientation: [0, 0, 0.469186392322971, 0.8830991616228355]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4245713050429997, 0.7648055893863389, 0.9000000000000001]
          orientation: [0, 0, 0.469186392322971, 0.8830991616228355]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.4245713050429997, 0.7648055893863389, 0.2000000000000001]
          orientation: [0, 0, 0.469186392322971, 0.8830991616228355]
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
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]