world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.1709783934485413, 0.9723868214175265, -0.26]
          orientation: [0, 0, 0.6802271708382763, 0.7330013615630971]
      id: Can1
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.6802271708382763, 0.7330013615630971]
          position: [-0.1366406947350752, 0.6689808267936976, 0.74]
      id: Can10
    - primitive_poses:
        - orientation: [0, 0, 0.6802271708382763, 0.7330013615630971]
          position: [-0.1436265187924408, 0.6695032986126108, -0.26]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.6802271708382763, 0.7330013615630971]
          position: [0.3383480109332623, 0.9342941510707394, -0.01000000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.6802271708382763, 0.7330013615630971]
          position: [0.2474425080402902, 0.6402551320266685, -0.01000000000000001]
      id: Can4
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
      primitive_poses:
        - position: [0.01943602334083326, 0.9581456716447454, 0.24]
          orientation: [0, 0, 0.6802271708382763, 0.7330013615630971]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.6802271708382763, 0.7330013615630971]
          position: [-0.2448169335337407, 0.6770713592468784, 0.24]
    - id: Can7
      primitive_poses:
        - orientation: [0, 0, 0.6802271708382763, 0.7330013615630971]
          position: [0.2928358067770752, 0.9376980220948258, 0.49]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.29964217821774, 0.6363511034682158, 0.49]
          orientation: [0, 0, 0.6802271708382763, 0.7330013615630971]
    - primitive_poses:
        - position: [0.0219752239663181, 0.9579557640893176, 0.74]
          orientation: [0, 0, 0.6802271708382763, 0.7330013615630971]
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: leg_bl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.6790642348908708, 1.1093704640465, 0.12]
          orientation: [0, 0, 0.6802271708382764, 0.7330013615630971]
    - primitive_poses:
        - orientation: [0, 0, 0.6802271708382764, 0.7330013615630971]
          position: [-0.3181506499024694, 1.183952456153209, 0.12]
      id: leg_br
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: leg_fl
      primitive_poses:
        - orientation: [0, 0, 0.6802271708382764, 0.7330013615630971]
          position: [0.6343150396268455, 0.5110415331704961, 0.12]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: leg_fr
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [-0.3628998451664946, 0.5856235252772046, 0.12]
          orientation: [0, 0, 0.6802271708382764, 0.7330013615630971]
    - id: shelf_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.6802271708382764, 0.7330013615630971]
          position: [0.1580821948621881, 0.8474969946618524, -0.35]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.6802271708382764, 0.7330013615630971]
          position: [0.1580821948621881, 0.8474969946618524, 0.15]
      id: shelf_middle
    - primitive_poses:
        - position: [0.1580821948621881, 0.8474969946618524, -0.09999999999999998]
          orientation: [0, 0, 0.6802271708382764, 0.7330013615630971]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_middle_bottom
    - primitive_poses:
        - orientation: [0, 0, 0.6802271708382764, 0.7330013615630971]
          position: [0.1580821948621881, 0.8474969946618524, 0.4000000000000001]
      id: shelf_middle_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.6802271708382764, 0.7330013615630971]
          position: [0.1580821948621881, 0.8474969946618524, 0.6500000000000001]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.6802271708382764, 0.7330013615630971]
          position: [0.1580821948621881, 0.8474969946618524, 0.9000000000000001]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      id: shelf_vert
      primitive_poses:
        - orientation: [0, 0, 0.6802271708382764, 0.7330013615630971]
          position: [0.1580821948621881, 0.8474969946618524, 0.2000000000000001]
robot_model_name: panda
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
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