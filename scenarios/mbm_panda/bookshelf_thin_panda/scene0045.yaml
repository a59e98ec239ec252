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
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.04506439955405279, 0.9795872302380204, -0.26]
          orientation: [0, 0, 0.6003674880872286, 0.7997242520067973]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.1177361420348132, 0.7144920428234832, 0.74]
          orientation: [0, 0, 0.6003674880872286, 0.7997242520067973]
      id: Can10
    - id: Can2
      primitive_poses:
        - position: [-0.1833976444300235, 0.7335778642705938, -0.26]
          orientation: [0, 0, 0.6003674880872286, 0.7997242520067973]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3685220741029672, 0.8855678246968439, -0.01000000000000001]
          orientation: [0, 0, 0.6003674880872286, 0.7997242520067973]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2727897214903384, 0.6009779344063806, -0.01000000000000001]
          orientation: [0, 0, 0.6003674880872286, 0.7997242520067973]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.1563833709213695, 1.038142030813112, 0.24]
          orientation: [0, 0, 0.6003674880872286, 0.7997242520067973]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.263165343326625, 0.756763932253383, 0.24]
          orientation: [0, 0, 0.6003674880872286, 0.7997242520067973]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4655909840273154, 0.8573528156687087, 0.49]
          orientation: [0, 0, 0.6003674880872286, 0.7997242520067973]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2877539319490295, 0.5966282890511382, 0.49]
          orientation: [0, 0, 0.6003674880872286, 0.7997242520067973]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.002130320775689865, 0.99330531423857, 0.74]
          orientation: [0, 0, 0.6003674880872286, 0.7997242520067973]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7411615444208116, 0.9855303537338096, 0.12]
          orientation: [0, 0, 0.6003674880872286, 0.7997242520067973]
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_br
      primitive_poses:
        - position: [-0.2190953362587056, 1.264648112229473, 0.12]
          orientation: [0, 0, 0.6003674880872286, 0.7997242520067973]
    - id: leg_fl
      primitive_poses:
        - position: [0.5736908893234138, 0.4093762253260992, 0.12]
          orientation: [0, 0, 0.6003674880872286, 0.7997242520067973]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.3865659913561035, 0.6884939838217623, 0.12]
          orientation: [0, 0, 0.6003674880872286, 0.7997242520067973]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.1772977765323541, 0.8370121687777858, -0.35]
          orientation: [0, 0, 0.6003674880872286, 0.7997242520067973]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.1772977765323541, 0.8370121687777858, 0.15]
          orientation: [0, 0, 0.6003674880872286, 0.7997242520067973]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.1772977765323541, 0.8370121687777858, -0.09999999999999998]
          orientation: [0, 0, 0.6003674880872286, 0.7997242520067973]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.1772977765323541, 0.8370121687777858, 0.4000000000000001]
          orientation: [0, 0, 0.6003674880872286, 0.7997242520067973]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.1772977765323541, 0.8370121687777858, 0.6500000000000001]
          orientation: [0, 0, 0.6003674880872286, 0.7997242520067973]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.1772977765323541, 0.8370121687777858, 0.9000000000000001]
          orientation: [0, 0, 0.6003674880872286, 0.7997242520067973]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.1772977765323541, 0.8370121687777858, 0.2000000000000001]
          orientation: [0, 0, 0.6003674880872286, 0.7997242520067973]