fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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
robot_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.2855864015834992, 0.9583529658902238]
          position: [0.7031577636212096, 0.8102156803229995, -0.26]
    - primitive_poses:
        - orientation: [0, 0, 0.2855864015834992, 0.9583529658902238]
          position: [0.5703694773647939, 0.4651715539637814, 0.74]
      id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.510977569703252, 0.5559740685381178, -0.26]
          orientation: [0, 0, 0.2855864015834992, 0.9583529658902238]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.991428783189206, 0.3694867243707839, -0.01000000000000001]
          orientation: [0, 0, 0.2855864015834992, 0.9583529658902238]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.2855864015834992, 0.9583529658902238]
          position: [0.827073770878353, 0.07270402310261664, -0.01000000000000001]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.2855864015834992, 0.9583529658902238]
          position: [0.7289186613115599, 0.7708306128941805, 0.24]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.2855864015834992, 0.9583529658902238]
          position: [0.4842984969640349, 0.5967629063885174, 0.24]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.055685121880244, 0.2712471264151762, 0.49]
          orientation: [0, 0, 0.2855864015834992, 0.9583529658902238]
    - primitive_poses:
        - position: [0.8920326487899731, -0.02660966609416648, 0.49]
          orientation: [0, 0, 0.2855864015834992, 0.9583529658902238]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.2855864015834992, 0.9583529658902238]
          position: [0.7991700226422088, 0.6634254037965812, 0.74]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [1.350711887188048, 0.1855629611745834, 0.12]
          orientation: [0, 0, 0.2855864015834992, 0.9583529658902238]
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - position: [0.8033267372371222, 1.02244377563576, 0.12]
          orientation: [0, 0, 0.2855864015834992, 0.9583529658902238]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - orientation: [0, 0, 0.2855864015834992, 0.9583529658902238]
          position: [0.848583398511342, -0.1428681287959721, 0.12]
      id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.3011982485604162, 0.6940126856652047, 0.12]
          orientation: [0, 0, 0.2855864015834992, 0.9583529658902238]
    - primitive_poses:
        - position: [0.8259550678742322, 0.439787823419894, -0.35]
          orientation: [0, 0, 0.2855864015834992, 0.9583529658902238]
      id: shelf_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [0.8259550678742322, 0.439787823419894, 0.15]
          orientation: [0, 0, 0.2855864015834992, 0.9583529658902238]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.2855864015834992, 0.9583529658902238]
          position: [0.8259550678742322, 0.439787823419894, -0.09999999999999998]
      id: shelf_middle_bottom
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.2855864015834992, 0.9583529658902238]
          position: [0.8259550678742322, 0.439787823419894, 0.4000000000000001]
    - primitive_poses:
        - orientation: [0, 0, 0.2855864015834992, 0.9583529658902238]
          position: [0.8259550678742322, 0.439787823419894, 0.6500000000000001]
      id: shelf_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8259550678742322, 0.439787823419894, 0.9000000000000001]
          orientation: [0, 0, 0.2855864015834992, 0.9583529658902238]
    - primitive_poses:
        - position: [0.8259550678742322, 0.439787823419894, 0.2000000000000001]
          orientation: [0, 0, 0.2855864015834992, 0.9583529658902238]
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]