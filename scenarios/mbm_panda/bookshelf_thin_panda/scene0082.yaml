world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.0724066311771855, 0.9973751950803524]
          position: [0.9759100080466591, 0.4578056692521407, -0.26]
      id: Can1
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7192535294497049, 0.1390791456898125, 0.74]
          orientation: [0, 0, 0.0724066311771855, 0.9973751950803524]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.0724066311771855, 0.9973751950803524]
          position: [0.7046385756028198, 0.2392064989907871, -0.26]
      id: Can2
    - primitive_poses:
        - position: [1.051813760232629, -0.0622125183943466, -0.01000000000000001]
          orientation: [0, 0, 0.0724066311771855, 0.9973751950803524]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can4
      primitive_poses:
        - orientation: [0, 0, 0.0724066311771855, 0.9973751950803524]
          position: [0.7581412830031015, -0.1273416641132979, -0.01000000000000001]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.9834531224555884, 0.4061276352791827, 0.24]
          orientation: [0, 0, 0.0724066311771855, 0.9973751950803524]
      id: Can5
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6932300282608037, 0.3173666945228732, 0.24]
          orientation: [0, 0, 0.0724066311771855, 0.9973751950803524]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.051349979830869, -0.05903514919923473, 0.49]
          orientation: [0, 0, 0.0724066311771855, 0.9973751950803524]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7922208492234319, -0.3608214823211587, 0.49]
          orientation: [0, 0, 0.0724066311771855, 0.9973751950803524]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.014044618922463, 0.196544655624606, 0.74]
          orientation: [0, 0, 0.0724066311771855, 0.9973751950803524]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.294459868796844, -0.3398624597552986, 0.12]
          orientation: [0, 0, 0.0724066311771855, 0.9973751950803524]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.150026713005931, 0.6496520997678434, 0.12]
          orientation: [0, 0, 0.0724066311771855, 0.9973751950803524]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7007511330829588, -0.4265223532298464, 0.12]
          orientation: [0, 0, 0.0724066311771855, 0.9973751950803524]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.5563179772920457, 0.5629922062932957, 0.12]
          orientation: [0, 0, 0.0724066311771855, 0.9973751950803524]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.925388923044445, 0.1115648732689986, -0.35]
          orientation: [0, 0, 0.0724066311771855, 0.9973751950803524]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.925388923044445, 0.1115648732689986, 0.15]
          orientation: [0, 0, 0.0724066311771855, 0.9973751950803524]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.925388923044445, 0.1115648732689986, -0.09999999999999998]
          orientation: [0, 0, 0.0724066311771855, 0.9973751950803524]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.925388923044445, 0.1115648732689986, 0.4000000000000001]
          orientation: [0, 0, 0.0724066311771855, 0.9973751950803524]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.925388923044445, 0.1115648732689986, 0.6500000000000001]
          orientation: [0, 0, 0.0724066311771855, 0.9973751950803524]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.925388923044445, 0.1115648732689986, 0.9000000000000001]
          orientation: [0, 0, 0.0724066311771855, 0.9973751950803524]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.925388923044445, 0.1115648732689986, 0.2000000000000001]
          orientation: [0, 0, 0.0724066311771855, 0.9973751950803524]
robot_model_name: panda
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
name: ""