world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.2173936432795838, 0.976084014755712]
          position: [1.028001361164638, -0.223412932689177, -0.26]
      id: Can1
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can10
      primitive_poses:
        - orientation: [0, 0, -0.2173936432795838, 0.976084014755712]
          position: [0.717574762336443, -0.178843152485406, 0.74]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.2173936432795838, 0.976084014755712]
          position: [0.7040326630873949, -0.2077366969398388, -0.26]
      id: Can2
    - primitive_poses:
        - orientation: [0, 0, -0.2173936432795838, 0.976084014755712]
          position: [0.8380788315108354, -0.6286333459006783, -0.01000000000000001]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.2173936432795838, 0.976084014755712]
          position: [0.5077819550126583, -0.6264589684052351, -0.01000000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.9718590603962649, -0.3431986493046524, 0.24]
          orientation: [0, 0, -0.2173936432795838, 0.976084014755712]
    - primitive_poses:
        - orientation: [0, 0, -0.2173936432795838, 0.976084014755712]
          position: [0.6933231562723416, -0.2305865967637186, 0.24]
      id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, -0.2173936432795838, 0.976084014755712]
          position: [0.8136403854441655, -0.6807754336847575, 0.49]
      id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.2173936432795838, 0.976084014755712]
          position: [0.5766143244500836, -0.4795976074250334, 0.49]
    - primitive_poses:
        - position: [1.066390626069034, -0.1415052526693218, 0.74]
          orientation: [0, 0, -0.2173936432795838, 0.976084014755712]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: leg_bl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.2173936432795838, 0.976084014755712]
          position: [0.8844881239274054, -1.000879900921047, 0.12]
    - primitive_poses:
        - position: [1.30887704415682, -0.09539989319778841, 0.12]
          orientation: [0, 0, -0.2173936432795838, 0.976084014755712]
      id: leg_br
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.3412001192934505, -0.7462465487833979, 0.12]
          orientation: [0, 0, -0.2173936432795838, 0.976084014755712]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7655890395228649, 0.1592334589398603, 0.12]
          orientation: [0, 0, -0.2173936432795838, 0.976084014755712]
      id: leg_fr
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_bottom
      primitive_poses:
        - position: [0.8250385817251352, -0.4208232209905932, -0.35]
          orientation: [0, 0, -0.2173936432795838, 0.976084014755712]
    - id: shelf_middle
      primitive_poses:
        - position: [0.8250385817251352, -0.4208232209905932, 0.15]
          orientation: [0, 0, -0.2173936432795838, 0.976084014755712]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.8250385817251352, -0.4208232209905932, -0.09999999999999998]
          orientation: [0, 0, -0.2173936432795838, 0.976084014755712]
    - id: shelf_middle_top
      primitive_poses:
        - position: [0.8250385817251352, -0.4208232209905932, 0.4000000000000001]
          orientation: [0, 0, -0.2173936432795838, 0.976084014755712]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8250385817251352, -0.4208232209905932, 0.6500000000000001]
          orientation: [0, 0, -0.2173936432795838, 0.976084014755712]
      id: shelf_top
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_top_top
      primitive_poses:
        - position: [0.8250385817251352, -0.4208232209905932, 0.9000000000000001]
          orientation: [0, 0, -0.2173936432795838, 0.976084014755712]
    - id: shelf_vert
      primitives:
        - dimensions: [0.62, 0.04, 1.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.2173936432795838, 0.976084014755712]
          position: [0.8250385817251352, -0.4208232209905932, 0.2000000000000001]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
name: ""
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
robot_model_name: panda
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