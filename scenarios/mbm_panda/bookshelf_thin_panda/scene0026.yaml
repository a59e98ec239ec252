robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
name: ""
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
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.1463584061242556, 0.9892316295776068]
          position: [0.7506535140466611, 0.7624443336689949, -0.26]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.1463584061242556, 0.9892316295776068]
          position: [0.4925544115219823, 0.5795551144537304, 0.74]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      primitive_poses:
        - position: [0.5388016235907993, 0.4266846001435419, -0.26]
          orientation: [0, 0, 0.1463584061242556, 0.9892316295776068]
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.1463584061242556, 0.9892316295776068]
          position: [0.9367062803834251, 0.1474454871134004, -0.01000000000000001]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.1463584061242556, 0.9892316295776068]
          position: [0.6792085977450667, -0.03743173015029595, -0.01000000000000001]
      id: Can4
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7859547006455693, 0.6457559905294151, 0.24]
          orientation: [0, 0, 0.1463584061242556, 0.9892316295776068]
    - id: Can6
      primitive_poses:
        - orientation: [0, 0, 0.1463584061242556, 0.9892316295776068]
          position: [0.5306661199235796, 0.4535765699325459, 0.24]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.9094290195995003, 0.2376106819105876, 0.49]
          orientation: [0, 0, 0.1463584061242556, 0.9892316295776068]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can7
    - id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.6990014512561903, -0.102857159285555, 0.49]
          orientation: [0, 0, 0.1463584061242556, 0.9892316295776068]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.1463584061242556, 0.9892316295776068]
          position: [0.8152154787053937, 0.5490342641588494, 0.74]
      id: Can9
    - id: leg_bl
      primitive_poses:
        - position: [1.203008382089101, -0.04212629799634474, 0.12]
          orientation: [0, 0, 0.1463584061242556, 0.9892316295776068]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.1463584061242556, 0.9892316295776068]
          position: [0.9134436529037442, 0.9150321359171902, 0.12]
      id: leg_br
    - id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.6287133217409803, -0.215865135507559, 0.12]
          orientation: [0, 0, 0.1463584061242556, 0.9892316295776068]
    - primitive_poses:
        - orientation: [0, 0, 0.1463584061242556, 0.9892316295776068]
          position: [0.3391485925556232, 0.741293298405976, 0.12]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_fr
    - id: shelf_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.7710784873223622, 0.3495835002048157, -0.35]
          orientation: [0, 0, 0.1463584061242556, 0.9892316295776068]
    - id: shelf_middle
      primitive_poses:
        - orientation: [0, 0, 0.1463584061242556, 0.9892316295776068]
          position: [0.7710784873223622, 0.3495835002048157, 0.15]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_middle_bottom
      primitive_poses:
        - position: [0.7710784873223622, 0.3495835002048157, -0.09999999999999998]
          orientation: [0, 0, 0.1463584061242556, 0.9892316295776068]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_middle_top
      primitive_poses:
        - orientation: [0, 0, 0.1463584061242556, 0.9892316295776068]
          position: [0.7710784873223622, 0.3495835002048157, 0.4000000000000001]
    - id: shelf_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.1463584061242556, 0.9892316295776068]
          position: [0.7710784873223622, 0.3495835002048157, 0.6500000000000001]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7710784873223622, 0.3495835002048157, 0.9000000000000001]
          orientation: [0, 0, 0.1463584061242556, 0.9892316295776068]
    - primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      id: shelf_vert
      primitive_poses:
        - position: [0.7710784873223622, 0.3495835002048157, 0.2000000000000001]
          orientation: [0, 0, 0.1463584061242556, 0.9892316295776068]