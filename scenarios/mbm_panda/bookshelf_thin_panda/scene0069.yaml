robot_model_name: panda
name: ""
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.1684784371852466, 0.985705339441568]
          position: [0.810546048976942, 0.635352889804965, -0.26]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - id: Can10
      primitive_poses:
        - position: [0.6207663478102928, 0.271066694162416, 0.74]
          orientation: [0, 0, 0.1684784371852466, 0.985705339441568]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.5939226177882738, 0.3472989993260222, -0.26]
          orientation: [0, 0, 0.1684784371852466, 0.985705339441568]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.017542270527048, 0.04751360234463563, -0.01000000000000001]
          orientation: [0, 0, 0.1684784371852466, 0.985705339441568]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7729147678714241, -0.1610127813332299, -0.01000000000000001]
          orientation: [0, 0, 0.1684784371852466, 0.985705339441568]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8732600907885312, 0.4572540946858568, 0.24]
          orientation: [0, 0, 0.1684784371852466, 0.985705339441568]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6061966029575255, 0.3124426592336254, 0.24]
          orientation: [0, 0, 0.1684784371852466, 0.985705339441568]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9962817968611331, 0.107890268146795, 0.49]
          orientation: [0, 0, 0.1684784371852466, 0.985705339441568]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7104332719106285, 0.01642561725202515, 0.49]
          orientation: [0, 0, 0.1684784371852466, 0.985705339441568]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8433218930504985, 0.5422742399541198, 0.74]
          orientation: [0, 0, 0.1684784371852466, 0.985705339441568]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.305534331661784, -0.1681867653460313, 0.12]
          orientation: [0, 0, 0.1684784371852466, 0.985705339441568]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.9733941414332477, 0.7750432670612025, 0.12]
          orientation: [0, 0, 0.1684784371852466, 0.985705339441568]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7395963122174442, -0.3674708794831533, 0.12]
          orientation: [0, 0, 0.1684784371852466, 0.985705339441568]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.4074561219889074, 0.5757591529240805, 0.12]
          orientation: [0, 0, 0.1684784371852466, 0.985705339441568]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8564952268253458, 0.2037861937890246, -0.35]
          orientation: [0, 0, 0.1684784371852466, 0.985705339441568]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8564952268253458, 0.2037861937890246, 0.15]
          orientation: [0, 0, 0.1684784371852466, 0.985705339441568]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8564952268253458, 0.2037861937890246, -0.09999999999999998]
          orientation: [0, 0, 0.1684784371852466, 0.985705339441568]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8564952268253458, 0.2037861937890246, 0.4000000000000001]
          orientation: [0, 0, 0.1684784371852466, 0.985705339441568]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8564952268253458, 0.2037861937890246, 0.6500000000000001]
          orientation: [0, 0, 0.1684784371852466, 0.985705339441568]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8564952268253458, 0.2037861937890246, 0.9000000000000001]
          orientation: [0, 0, 0.1684784371852466, 0.985705339441568]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.8564952268253458, 0.2037861937890246, 0.2000000000000001]
          orientation: [0, 0, 0.1684784371852466, 0.985705339441568]
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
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