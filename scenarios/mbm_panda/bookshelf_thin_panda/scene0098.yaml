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
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
world:
  collision_objects:
    - primitive_poses:
        - position: [1.114254202595858, -0.268899555648733, -0.26]
          orientation: [0, 0, -0.3599879889907609, 0.9329569377963743]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.3599879889907609, 0.9329569377963743]
          position: [0.6921100232258465, -0.2878538276600114, 0.74]
      id: Can10
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.7226231769854449, -0.2542012290466872, -0.26]
          orientation: [0, 0, -0.3599879889907609, 0.9329569377963743]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.3599879889907609, 0.9329569377963743]
          position: [0.7709844457743948, -0.6474877354684696, -0.01000000000000001]
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.3599879889907609, 0.9329569377963743]
          position: [0.4034989858738153, -0.6061595482651064, -0.01000000000000001]
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.9810181231065463, -0.4158440615884484, 0.24]
          orientation: [0, 0, -0.3599879889907609, 0.9329569377963743]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7513881662981186, -0.2224766604530044, 0.24]
          orientation: [0, 0, -0.3599879889907609, 0.9329569377963743]
    - id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.7603580071407323, -0.6592075097286203, 0.49]
          orientation: [0, 0, -0.3599879889907609, 0.9329569377963743]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.3599879889907609, 0.9329569377963743]
          position: [0.4199283472956677, -0.5880397986725584, 0.49]
    - primitive_poses:
        - position: [0.9045136644822979, -0.5002199297302865, 0.74]
          orientation: [0, 0, -0.3599879889907609, 0.9329569377963743]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can9
    - id: leg_bl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.6246679325393673, -1.106607552234877, 0.12]
          orientation: [0, 0, -0.3599879889907609, 0.9329569377963743]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.296374516243958, -0.3657902566701011, 0.12]
          orientation: [0, 0, -0.3599879889907609, 0.9329569377963743]
    - id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.3599879889907609, 0.9329569377963743]
          position: [0.1801775552005019, -0.7035836020121226, 0.12]
    - primitive_poses:
        - position: [0.8518841389050922, 0.03723369355265316, 0.12]
          orientation: [0, 0, -0.3599879889907609, 0.9329569377963743]
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - orientation: [0, 0, -0.3599879889907609, 0.9329569377963743]
          position: [0.7382760357222298, -0.5346869293411118, -0.35]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.7382760357222298, -0.5346869293411118, 0.15]
          orientation: [0, 0, -0.3599879889907609, 0.9329569377963743]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.7382760357222298, -0.5346869293411118, -0.09999999999999998]
          orientation: [0, 0, -0.3599879889907609, 0.9329569377963743]
      id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_middle_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.3599879889907609, 0.9329569377963743]
          position: [0.7382760357222298, -0.5346869293411118, 0.4000000000000001]
    - primitive_poses:
        - orientation: [0, 0, -0.3599879889907609, 0.9329569377963743]
          position: [0.7382760357222298, -0.5346869293411118, 0.6500000000000001]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.7382760357222298, -0.5346869293411118, 0.9000000000000001]
          orientation: [0, 0, -0.3599879889907609, 0.9329569377963743]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - orientation: [0, 0, -0.3599879889907609, 0.9329569377963743]
          position: [0.7382760357222298, -0.5346869293411118, 0.2000000000000001]
robot_model_name: panda
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
name: ""