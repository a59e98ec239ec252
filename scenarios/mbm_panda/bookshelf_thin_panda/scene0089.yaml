fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""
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
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.4872762198107856, 0.8732478947051123]
          position: [0.6061965980300904, -0.7695926106938231, -0.26]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5637611664301431, -0.4432615822704771, 0.74]
          orientation: [0, 0, -0.4872762198107856, 0.8732478947051123]
      id: Can10
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
      primitive_poses:
        - position: [0.5866466205200543, -0.429140159602575, -0.26]
          orientation: [0, 0, -0.4872762198107856, 0.8732478947051123]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2738922679586314, -0.9746403183284214, -0.01000000000000001]
          orientation: [0, 0, -0.4872762198107856, 0.8732478947051123]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.1671519011306927, -0.6879885187470692, -0.01000000000000001]
          orientation: [0, 0, -0.4872762198107856, 0.8732478947051123]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7323089110833604, -0.6917752657001269, 0.24]
          orientation: [0, 0, -0.4872762198107856, 0.8732478947051123]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5419572902519587, -0.4567156194987128, 0.24]
          orientation: [0, 0, -0.4872762198107856, 0.8732478947051123]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2707949968651844, -0.9765514831257552, 0.49]
          orientation: [0, 0, -0.4872762198107856, 0.8732478947051123]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.09851191034107901, -0.7303426847624312, 0.49]
          orientation: [0, 0, -0.4872762198107856, 0.8732478947051123]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8479646616251397, -0.6204101212307451, 0.74]
          orientation: [0, 0, -0.4872762198107856, 0.8732478947051123]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.2065024727533609, -1.251233536882761, 0.12]
          orientation: [0, 0, -0.4872762198107856, 0.8732478947051123]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.057528338932629, -0.7261097656689391, 0.12]
          orientation: [0, 0, -0.4872762198107856, 0.8732478947051123]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.1085717899749322, -0.7406180171752003, 0.12]
          orientation: [0, 0, -0.4872762198107856, 0.8732478947051123]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7424540762043359, -0.2154942459613783, 0.12]
          orientation: [0, 0, -0.4872762198107856, 0.8732478947051123]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4744782744788484, -0.7333638914220698, -0.35]
          orientation: [0, 0, -0.4872762198107856, 0.8732478947051123]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4744782744788484, -0.7333638914220698, 0.15]
          orientation: [0, 0, -0.4872762198107856, 0.8732478947051123]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4744782744788484, -0.7333638914220698, -0.09999999999999998]
          orientation: [0, 0, -0.4872762198107856, 0.8732478947051123]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4744782744788484, -0.7333638914220698, 0.4000000000000001]
          orientation: [0, 0, -0.4872762198107856, 0.8732478947051123]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4744782744788484, -0.7333638914220698, 0.6500000000000001]
          orientation: [0, 0, -0.4872762198107856, 0.8732478947051123]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4744782744788484, -0.7333638914220698, 0.9000000000000001]
          orientation: [0, 0, -0.4872762198107856, 0.8732478947051123]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.4744782744788484, -0.7333638914220698, 0.2000000000000001]
          orientation: [0, 0, -0.4872762198107856, 0.8732478947051123]
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
robot_model_name: panda