name: ""
robot_model_name: panda
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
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
        - position: [0.693766616800275, 0.2769276243420251, 0.3538572110348721]
          orientation: [0, 0, 0.1185424193714145, 0.9929489890269145]
      id: Cube1
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
    - id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.1185424193714145, 0.9929489890269145]
          position: [0.693766616800275, 0.2769276243420251, 0.273857211034872]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      id: side_back
      primitive_poses:
        - position: [1.033930003166975, 0.3593222271721804, 0.6338572110348721]
          orientation: [0, 0, 0.1185424193714145, 0.9929489890269145]
    - primitive_poses:
        - position: [0.742361386281232, 0.2886982818891902, 0.983857211034872]
          orientation: [0, 0, 0.1185424193714145, 0.9929489890269145]
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      id: side_cap
    - primitive_poses:
        - position: [0.3536032304335748, 0.1945330215118697, 0.4338572110348721]
          orientation: [0, 0, 0.1185424193714145, 0.9929489890269145]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      id: side_frontA
    - id: side_frontB
      primitive_poses:
        - position: [0.3536032304335748, 0.1945330215118697, 0.733857211034872]
          orientation: [0, 0, 0.1185424193714145, 0.9929489890269145]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [0.7761612196304303, -0.06323576202467499, 0.6338572110348721]
          orientation: [0, 0, 0.1185424193714145, 0.9929489890269145]
    - id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.1185424193714145, 0.9929489890269145]
          position: [0.6113720139701196, 0.6170910107087253, 0.6338572110348721]