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
name: ""
world:
  collision_objects:
    - primitive_poses:
        - position: [0.9834242422474843, -0.3210936311766609, -0.26]
          orientation: [0, 0, -0.2279318251672116, 0.9736770938437156]
      id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7997203530658311, -0.01608124368913499, 0.74]
          orientation: [0, 0, -0.2279318251672116, 0.9736770938437156]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      primitive_poses:
        - orientation: [0, 0, -0.2279318251672116, 0.9736770938437156]
          position: [0.7204117966073653, -0.1761932052123617, -0.26]
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.2279318251672116, 0.9736770938437156]
          position: [0.7547898092028169, -0.7826719170669588, -0.01000000000000001]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.2279318251672116, 0.9736770938437156]
          position: [0.5615325785150722, -0.4969462789031657, -0.01000000000000001]
    - id: Can5
      primitive_poses:
        - orientation: [0, 0, -0.2279318251672116, 0.9736770938437156]
          position: [1.062201017405613, -0.1620552555425294, 0.24]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.2279318251672116, 0.9736770938437156]
          position: [0.683830118656393, -0.2500460714615232, 0.24]
    - primitive_poses:
        - position: [0.7935418432629761, -0.7044374306072743, 0.49]
          orientation: [0, 0, -0.2279318251672116, 0.9736770938437156]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4768491274486296, -0.6679093384301049, 0.49]
          orientation: [0, 0, -0.2279318251672116, 0.9736770938437156]
    - primitive_poses:
        - orientation: [0, 0, -0.2279318251672116, 0.9736770938437156]
          position: [0.9635231864405014, -0.3612708481621693, 0.74]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.8336851772257241, -1.073982594784212, 0.12]
          orientation: [0, 0, -0.2279318251672116, 0.9736770938437156]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.277549171472333, -0.1778884286323243, 0.12]
          orientation: [0, 0, -0.2279318251672116, 0.9736770938437156]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.2960286775345917, -0.8076641982362462, 0.12]
          orientation: [0, 0, -0.2279318251672116, 0.9736770938437156]
    - primitive_poses:
        - position: [0.7398926717812007, 0.08842996791564101, 0.12]
          orientation: [0, 0, -0.2279318251672116, 0.9736770938437156]
      id: leg_fr
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitive_poses:
        - position: [0.7867889245034623, -0.4927763134342854, -0.35]
          orientation: [0, 0, -0.2279318251672116, 0.9736770938437156]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7867889245034623, -0.4927763134342854, 0.15]
          orientation: [0, 0, -0.2279318251672116, 0.9736770938437156]
    - id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.7867889245034623, -0.4927763134342854, -0.09999999999999998]
          orientation: [0, 0, -0.2279318251672116, 0.9736770938437156]
    - primitive_poses:
        - orientation: [0, 0, -0.2279318251672116, 0.9736770938437156]
          position: [0.7867889245034623, -0.4927763134342854, 0.4000000000000001]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.2279318251672116, 0.9736770938437156]
          position: [0.7867889245034623, -0.4927763134342854, 0.6500000000000001]
    - primitive_poses:
        - orientation: [0, 0, -0.2279318251672116, 0.9736770938437156]
          position: [0.7867889245034623, -0.4927763134342854, 0.9000000000000001]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, -0.2279318251672116, 0.9736770938437156]
          position: [0.7867889245034623, -0.4927763134342854, 0.2000000000000001]
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []