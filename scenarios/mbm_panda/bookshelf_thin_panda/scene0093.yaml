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
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_model_name: panda
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [-0.3519369836403516, 1.007453075041604, -0.26]
          orientation: [0, 0, 0.6761430424360777, 0.7367703754666609]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can10
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.6761430424360777, 0.7367703754666609]
          position: [-0.2278977246541736, 0.6956817571272719, 0.74]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.6761430424360777, 0.7367703754666609]
          position: [-0.1001079950730814, 0.6846947544448305, -0.26]
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.6761430424360777, 0.7367703754666609]
          position: [0.307489252347229, 0.950757456016366, -0.01000000000000001]
    - primitive_poses:
        - orientation: [0, 0, 0.6761430424360777, 0.7367703754666609]
          position: [0.3589190369407714, 0.6452288971448595, -0.01000000000000001]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.6761430424360777, 0.7367703754666609]
          position: [-0.3485057734777603, 1.007158069211448, 0.24]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.6761430424360777, 0.7367703754666609]
          position: [-0.07951632245366262, 0.6829243401631262, 0.24]
    - id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.6761430424360777, 0.7367703754666609]
          position: [0.3019392933699533, 0.9512346259295558, 0.49]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.419506632406246, 0.6400197455480607, 0.49]
          orientation: [0, 0, 0.6761430424360777, 0.7367703754666609]
    - primitive_poses:
        - position: [-0.1806247130721146, 0.9927241263034035, 0.74]
          orientation: [0, 0, 0.6761430424360777, 0.7367703754666609]
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.6761430424360777, 0.7367703754666609]
          position: [0.59336130538875, 1.12691682514299, 0.12]
    - primitive_poses:
        - position: [-0.4029630211008488, 1.212577997473559, 0.12]
          orientation: [0, 0, 0.6761430424360777, 0.7367703754666609]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.5419646019904087, 0.5291222292492314, 0.12]
          orientation: [0, 0, 0.6761430424360777, 0.7367703754666609]
    - primitive_poses:
        - position: [-0.45435972449919, 0.6147834015798, 0.12]
          orientation: [0, 0, 0.6761430424360777, 0.7367703754666609]
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - orientation: [0, 0, 0.6761430424360777, 0.7367703754666609]
          position: [0.06950079044478001, 0.8708501133613954, -0.35]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.06950079044478001, 0.8708501133613954, 0.15]
          orientation: [0, 0, 0.6761430424360777, 0.7367703754666609]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.06950079044478001, 0.8708501133613954, -0.09999999999999998]
          orientation: [0, 0, 0.6761430424360777, 0.7367703754666609]
    - id: shelf_middle_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.06950079044478001, 0.8708501133613954, 0.4000000000000001]
          orientation: [0, 0, 0.6761430424360777, 0.7367703754666609]
    - primitive_poses:
        - orientation: [0, 0, 0.6761430424360777, 0.7367703754666609]
          position: [0.06950079044478001, 0.8708501133613954, 0.6500000000000001]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.06950079044478001, 0.8708501133613954, 0.9000000000000001]
          orientation: [0, 0, 0.6761430424360777, 0.7367703754666609]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - orientation: [0, 0, 0.6761430424360777, 0.7367703754666609]
          position: [0.06950079044478001, 0.8708501133613954, 0.2000000000000001]