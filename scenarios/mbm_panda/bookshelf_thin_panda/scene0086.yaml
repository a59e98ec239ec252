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
robot_model_name: panda
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
name: ""
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - position: [1.025932500753996, -0.1043367011066835, -0.26]
          orientation: [0, 0, -0.08192604522142176, 0.9966384114182926]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.08192604522142176, 0.9966384114182926]
          position: [0.7663087717441494, 0.1642551561489896, 0.74]
      id: Can10
    - id: Can2
      primitive_poses:
        - position: [0.7498026026741381, 0.064533992848593, -0.26]
          orientation: [0, 0, -0.08192604522142176, 0.9966384114182926]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.08192604522142176, 0.9966384114182926]
          position: [0.9754622105634617, -0.409250338460164, -0.01000000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.08192604522142176, 0.9966384114182926]
          position: [0.6542626214606864, -0.51266584243075, -0.01000000000000001]
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.08192604522142176, 0.9966384114182926]
          position: [1.037151871801479, -0.03655545352534714, 0.24]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can6
      primitive_poses:
        - position: [0.7688827487214616, 0.1798057043953633, 0.24]
          orientation: [0, 0, -0.08192604522142176, 0.9966384114182926]
    - primitive_poses:
        - position: [0.9497844810552047, -0.5643810078853597, 0.49]
          orientation: [0, 0, -0.08192604522142176, 0.9966384114182926]
      id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can8
      primitive_poses:
        - position: [0.6507236095585488, -0.5340465990629042, 0.49]
          orientation: [0, 0, -0.08192604522142176, 0.9966384114182926]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [1.033111725508806, -0.0609637875549015, 0.74]
          orientation: [0, 0, -0.08192604522142176, 0.9966384114182926]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.125226820350176, -0.7291853149568912, 0.12]
          orientation: [0, 0, -0.08192604522142174, 0.9966384114182925]
      id: leg_bl
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_br
      primitive_poses:
        - orientation: [0, 0, -0.08192604522142174, 0.9966384114182925]
          position: [1.288528107476698, 0.257390931271864, 0.12]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_fl
      primitive_poses:
        - position: [0.5332810726129227, -0.631204542680978, 0.12]
          orientation: [0, 0, -0.08192604522142174, 0.9966384114182925]
    - id: leg_fr
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.6965823597394447, 0.3553717035477771, 0.12]
          orientation: [0, 0, -0.08192604522142174, 0.9966384114182925]
    - id: shelf_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.9109045900448103, -0.1869068057045571, -0.35]
          orientation: [0, 0, -0.08192604522142174, 0.9966384114182925]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.08192604522142174, 0.9966384114182925]
          position: [0.9109045900448103, -0.1869068057045571, 0.15]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_middle_bottom
      primitive_poses:
        - position: [0.9109045900448103, -0.1869068057045571, -0.09999999999999998]
          orientation: [0, 0, -0.08192604522142174, 0.9966384114182925]
    - primitive_poses:
        - position: [0.9109045900448103, -0.1869068057045571, 0.4000000000000001]
          orientation: [0, 0, -0.08192604522142174, 0.9966384114182925]
      id: shelf_middle_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [0.9109045900448103, -0.1869068057045571, 0.6500000000000001]
          orientation: [0, 0, -0.08192604522142174, 0.9966384114182925]
      id: shelf_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.08192604522142174, 0.9966384114182925]
          position: [0.9109045900448103, -0.1869068057045571, 0.9000000000000001]
    - id: shelf_vert
      primitive_poses:
        - orientation: [0, 0, -0.08192604522142174, 0.9966384114182925]
          position: [0.9109045900448103, -0.1869068057045571, 0.2000000000000001]
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]