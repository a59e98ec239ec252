robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
world:
  collision_objects:
    - primitive_poses:
        - position: [1.014726453014215, 0.02010344609102329, -0.26]
          orientation: [0, 0, -0.1273856064033387, 0.9918532690278606]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.1273856064033387, 0.9918532690278606]
          position: [0.6617905457202592, -0.144053151872313, 0.74]
      id: Can10
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.1273856064033387, 0.9918532690278606]
          position: [0.7424007151232789, 0.1645949346509239, -0.26]
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.1273856064033387, 0.9918532690278606]
          position: [0.8617757936623336, -0.5655289708985051, -0.01000000000000001]
    - primitive_poses:
        - position: [0.6023589927094766, -0.3716104842998416, -0.01000000000000001]
          orientation: [0, 0, -0.1273856064033387, 0.9918532690278606]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.1273856064033387, 0.9918532690278606]
          position: [1.0229060444912, 0.05142226450574508, 0.24]
      id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.685880045086369, -0.05181692485882648, 0.24]
          orientation: [0, 0, -0.1273856064033387, 0.9918532690278606]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.1273856064033387, 0.9918532690278606]
          position: [0.8513885544273632, -0.6053006465800679, 0.49]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.1273856064033387, 0.9918532690278606]
          position: [0.5613166744360796, -0.5287573194370863, 0.49]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9610277633656579, -0.1855033393998847, 0.74]
          orientation: [0, 0, -0.1273856064033387, 0.9918532690278606]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, -0.1273856064033387, 0.9918532690278606]
          position: [1.006002151234506, -0.8047669194857519, 0.12]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.258697811511002, 0.1627788950767555, 0.12]
          orientation: [0, 0, -0.1273856064033387, 0.9918532690278606]
    - id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.1273856064033387, 0.9918532690278606]
          position: [0.4254746624970021, -0.6531495233198543, 0.12]
    - primitive_poses:
        - position: [0.6781703227734976, 0.3143962912426529, 0.12]
          orientation: [0, 0, -0.1273856064033387, 0.9918532690278606]
      id: leg_fr
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.1273856064033387, 0.9918532690278606]
          position: [0.8420862370040021, -0.2451853141215494, -0.35]
      id: shelf_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8420862370040021, -0.2451853141215494, 0.15]
          orientation: [0, 0, -0.1273856064033387, 0.9918532690278606]
    - primitive_poses:
        - position: [0.8420862370040021, -0.2451853141215494, -0.09999999999999998]
          orientation: [0, 0, -0.1273856064033387, 0.9918532690278606]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.1273856064033387, 0.9918532690278606]
          position: [0.8420862370040021, -0.2451853141215494, 0.4000000000000001]
    - primitive_poses:
        - position: [0.8420862370040021, -0.2451853141215494, 0.6500000000000001]
          orientation: [0, 0, -0.1273856064033387, 0.9918532690278606]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.1273856064033387, 0.9918532690278606]
          position: [0.8420862370040021, -0.2451853141215494, 0.9000000000000001]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - orientation: [0, 0, -0.1273856064033387, 0.9918532690278606]
          position: [0.8420862370040021, -0.2451853141215494, 0.2000000000000001]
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
robot_model_name: panda