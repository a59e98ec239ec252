world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.527334573176539, 0.8496577239881467]
          position: [0.5804630734162677, -0.8237639516804521, -0.26]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.7258371297812625, -0.4169799494897007, 0.74]
          orientation: [0, 0, -0.527334573176539, 0.8496577239881467]
      id: Can10
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      primitive_poses:
        - position: [0.7685594084846353, -0.3958198761572378, -0.26]
          orientation: [0, 0, -0.527334573176539, 0.8496577239881467]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3060187101764346, -0.9596945019246613, -0.01000000000000001]
          orientation: [0, 0, -0.527334573176539, 0.8496577239881467]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2449836249835097, -0.6551436367391102, -0.01000000000000001]
          orientation: [0, 0, -0.527334573176539, 0.8496577239881467]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8837430991122184, -0.6735512809436058, 0.24]
          orientation: [0, 0, -0.527334573176539, 0.8496577239881467]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6187731566135043, -0.4700080554862036, 0.24]
          orientation: [0, 0, -0.527334573176539, 0.8496577239881467]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.480822567283668, -0.8731152615974268, 0.49]
          orientation: [0, 0, -0.527334573176539, 0.8496577239881467]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.06672560726919126, -0.7434337008792669, 0.49]
          orientation: [0, 0, -0.527334573176539, 0.8496577239881467]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7336838104930125, -0.7478746936399637, 0.74]
          orientation: [0, 0, -0.527334573176539, 0.8496577239881467]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.1702774478397142, -1.250113723981211, 0.12]
          orientation: [0, 0, -0.527334573176539, 0.8496577239881467]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.066385234290592, -0.8062772281157762, 0.12]
          orientation: [0, 0, -0.527334573176539, 0.8496577239881467]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.09602444967954682, -0.7124490521106845, 0.12]
          orientation: [0, 0, -0.527334573176539, 0.8496577239881467]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.8000833367713309, -0.2686125562452497, 0.12]
          orientation: [0, 0, -0.527334573176539, 0.8496577239881467]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4851803923055225, -0.7593631401132306, -0.35]
          orientation: [0, 0, -0.527334573176539, 0.8496577239881467]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4851803923055225, -0.7593631401132306, 0.15]
          orientation: [0, 0, -0.527334573176539, 0.8496577239881467]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4851803923055225, -0.7593631401132306, -0.09999999999999998]
          orientation: [0, 0, -0.527334573176539, 0.8496577239881467]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4851803923055225, -0.7593631401132306, 0.4000000000000001]
          orientation: [0, 0, -0.527334573176539, 0.8496577239881467]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4851803923055225, -0.7593631401132306, 0.6500000000000001]
          orientation: [0, 0, -0.527334573176539, 0.8496577239881467]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4851803923055225, -0.7593631401132306, 0.9000000000000001]
          orientation: [0, 0, -0.527334573176539, 0.8496577239881467]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.4851803923055225, -0.7593631401132306, 0.2000000000000001]
          orientation: [0, 0, -0.527334573176539, 0.8496577239881467]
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
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
name: ""