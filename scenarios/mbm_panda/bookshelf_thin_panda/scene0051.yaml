robot_model_name: panda
name: ""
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
    - primitive_poses:
        - position: [0.7939076556753006, 0.6747203360473384, -0.26]
          orientation: [0, 0, 0.1512790027624477, 0.988491104321733]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.5726113035752348, 0.3776969656035072, 0.74]
          orientation: [0, 0, 0.1512790027624477, 0.988491104321733]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can10
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5774448330045647, 0.3622751426518782, -0.26]
          orientation: [0, 0, 0.1512790027624477, 0.988491104321733]
      id: Can2
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.1512790027624477, 0.988491104321733]
          position: [0.9287458654674366, 0.2445065494278151, -0.01000000000000001]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.7088075584564748, -0.05684978954981881, -0.01000000000000001]
          orientation: [0, 0, 0.1512790027624477, 0.988491104321733]
      id: Can4
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8864236450908265, 0.3795395101474499, 0.24]
          orientation: [0, 0, 0.1512790027624477, 0.988491104321733]
      id: Can5
    - primitive_poses:
        - orientation: [0, 0, 0.1512790027624477, 0.988491104321733]
          position: [0.5276439621282228, 0.5211694298846246, 0.24]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.1512790027624477, 0.988491104321733]
          position: [0.9696586761504561, 0.1139704407660103, 0.49]
    - id: Can8
      primitive_poses:
        - orientation: [0, 0, 0.1512790027624477, 0.988491104321733]
          position: [0.6771887988797086, 0.0440327889618865, 0.49]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can9
      primitive_poses:
        - position: [0.8846914725762239, 0.385066166855027, 0.74]
          orientation: [0, 0, 0.1512790027624477, 0.988491104321733]
    - primitive_poses:
        - position: [1.244899710870611, -0.09548497792294204, 0.12]
          orientation: [0, 0, 0.1512790027624477, 0.988491104321733]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_bl
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_br
      primitive_poses:
        - position: [0.9458238138679259, 0.8587443487234566, 0.12]
          orientation: [0, 0, 0.1512790027624477, 0.988491104321733]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_fl
      primitive_poses:
        - position: [0.6723621148827715, -0.2749305161245529, 0.12]
          orientation: [0, 0, 0.1512790027624477, 0.988491104321733]
    - id: leg_fr
      primitive_poses:
        - position: [0.3732862178800868, 0.6792988105218457, 0.12]
          orientation: [0, 0, 0.1512790027624477, 0.988491104321733]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_bottom
      primitive_poses:
        - orientation: [0, 0, 0.1512790027624477, 0.988491104321733]
          position: [0.8090929643753488, 0.2919069162994519, -0.35]
    - primitive_poses:
        - orientation: [0, 0, 0.1512790027624477, 0.988491104321733]
          position: [0.8090929643753488, 0.2919069162994519, 0.15]
      id: shelf_middle
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.1512790027624477, 0.988491104321733]
          position: [0.8090929643753488, 0.2919069162994519, -0.09999999999999998]
    - id: shelf_middle_top
      primitive_poses:
        - orientation: [0, 0, 0.1512790027624477, 0.988491104321733]
          position: [0.8090929643753488, 0.2919069162994519, 0.4000000000000001]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [0.8090929643753488, 0.2919069162994519, 0.6500000000000001]
          orientation: [0, 0, 0.1512790027624477, 0.988491104321733]
      id: shelf_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.1512790027624477, 0.988491104321733]
          position: [0.8090929643753488, 0.2919069162994519, 0.9000000000000001]
      id: shelf_top_top
    - primitive_poses:
        - position: [0.8090929643753488, 0.2919069162994519, 0.2000000000000001]
          orientation: [0, 0, 0.1512790027624477, 0.988491104321733]
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]