robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.03516406924159638, 0.9993815528787652]
          position: [1.037775893177727, 0.2125108122757882, -0.26]
    - id: Can10
      primitive_poses:
        - orientation: [0, 0, 0.03516406924159638, 0.9993815528787652]
          position: [0.7229613920814273, 0.4122124338348434, 0.74]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can2
      primitive_poses:
        - position: [0.7185091740969707, 0.4754013080492199, -0.26]
          orientation: [0, 0, 0.03516406924159638, 0.9993815528787652]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.03516406924159638, 0.9993815528787652]
          position: [1.074873822493167, -0.3140079694440415, -0.01000000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.03516406924159638, 0.9993815528787652]
          position: [0.7740765564778692, -0.3132483824976215, -0.01000000000000001]
      id: Can4
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.03516406924159638, 0.9993815528787652]
          position: [1.033835310496217, 0.268438213913027, 0.24]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7353155568996836, 0.2368738117256292, 0.24]
          orientation: [0, 0, 0.03516406924159638, 0.9993815528787652]
      id: Can6
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can7
      primitive_poses:
        - position: [1.063810174844816, -0.1569852355966654, 0.49]
          orientation: [0, 0, 0.03516406924159638, 0.9993815528787652]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can8
      primitive_poses:
        - orientation: [0, 0, 0.03516406924159638, 0.9993815528787652]
          position: [0.7562381697815321, -0.06007399232233132, 0.49]
    - id: Can9
      primitive_poses:
        - position: [1.022492381922212, 0.4294246906281703, 0.74]
          orientation: [0, 0, 0.03516406924159638, 0.9993815528787652]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.03516406924159638, 0.9993815528787652]
          position: [1.281456354268685, -0.4003945248320359, 0.12]
      id: leg_bl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.03516406924159638, 0.9993815528787652]
          position: [1.211171710020279, 0.5971324516367086, 0.12]
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.03516406924159638, 0.9993815528787652]
          position: [0.6829401683874381, -0.4425653113810795, 0.12]
      id: leg_fl
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.6126555241390321, 0.554961665087665, 0.12]
          orientation: [0, 0, 0.03516406924159638, 0.9993815528787652]
    - primitive_poses:
        - orientation: [0, 0, 0.03516406924159638, 0.9993815528787652]
          position: [0.9470559392038584, 0.0772835701278146, -0.35]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_bottom
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.03516406924159638, 0.9993815528787652]
          position: [0.9470559392038584, 0.0772835701278146, 0.15]
      id: shelf_middle
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.03516406924159638, 0.9993815528787652]
          position: [0.9470559392038584, 0.0772835701278146, -0.09999999999999998]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9470559392038584, 0.0772835701278146, 0.4000000000000001]
          orientation: [0, 0, 0.03516406924159638, 0.9993815528787652]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9470559392038584, 0.0772835701278146, 0.6500000000000001]
          orientation: [0, 0, 0.03516406924159638, 0.9993815528787652]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_top_top
      primitive_poses:
        - orientation: [0, 0, 0.03516406924159638, 0.9993815528787652]
          position: [0.9470559392038584, 0.0772835701278146, 0.9000000000000001]
    - primitives:
        - dimensions: [0.62, 0.04, 1.4]
          type: box
      id: shelf_vert
      primitive_poses:
        - position: [0.9470559392038584, 0.0772835701278146, 0.2000000000000001]
          orientation: [0, 0, 0.03516406924159638, 0.9993815528787652]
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