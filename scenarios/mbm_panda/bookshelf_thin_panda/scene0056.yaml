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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7286418659149306, 0.8186847011679815, -0.26]
          orientation: [0, 0, 0.3186511134623506, 0.9478720735886274]
    - primitive_poses:
        - position: [0.4009462968683009, 0.7543690114749991, 0.74]
          orientation: [0, 0, 0.3186511134623506, 0.9478720735886274]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can10
    - primitive_poses:
        - position: [0.4878666441302445, 0.6397009119494496, -0.26]
          orientation: [0, 0, 0.3186511134623506, 0.9478720735886274]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.3186511134623506, 0.9478720735886274]
          position: [1.121810385867534, 0.3000042264987638, -0.01000000000000001]
      id: Can3
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.7416750749831009, 0.3048687198764961, -0.01000000000000001]
          orientation: [0, 0, 0.3186511134623506, 0.9478720735886274]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
      primitive_poses:
        - position: [0.8028528576323745, 0.7207831895863389, 0.24]
          orientation: [0, 0, 0.3186511134623506, 0.9478720735886274]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.3186511134623506, 0.9478720735886274]
          position: [0.5367198756730601, 0.575252167861781, 0.24]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.3186511134623506, 0.9478720735886274]
          position: [1.129363140588901, 0.2900403911326704, 0.49]
    - primitive_poses:
        - position: [0.7167653178638638, 0.3377304674244901, 0.49]
          orientation: [0, 0, 0.3186511134623506, 0.9478720735886274]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.8287095167579726, 0.6866722586546302, 0.74]
          orientation: [0, 0, 0.3186511134623506, 0.9478720735886274]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.3186511134623506, 0.9478720735886274]
          position: [1.336333489203102, 0.3480799307479837, 0.12]
    - primitive_poses:
        - position: [0.7322525058653356, 1.145002866526392, 0.12]
          orientation: [0, 0, 0.3186511134623506, 0.9478720735886274]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - orientation: [0, 0, 0.3186511134623506, 0.9478720735886274]
          position: [0.8581797277360573, -0.01436865925467627, 0.12]
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - position: [0.2540987443982907, 0.782554276523732, 0.12]
          orientation: [0, 0, 0.3186511134623506, 0.9478720735886274]
      id: leg_fr
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitive_poses:
        - position: [0.7952161168006965, 0.5653171036358579, -0.35]
          orientation: [0, 0, 0.3186511134623506, 0.9478720735886274]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7952161168006965, 0.5653171036358579, 0.15]
          orientation: [0, 0, 0.3186511134623506, 0.9478720735886274]
    - primitive_poses:
        - position: [0.7952161168006965, 0.5653171036358579, -0.09999999999999998]
          orientation: [0, 0, 0.3186511134623506, 0.9478720735886274]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.7952161168006965, 0.5653171036358579, 0.4000000000000001]
          orientation: [0, 0, 0.3186511134623506, 0.9478720735886274]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.3186511134623506, 0.9478720735886274]
          position: [0.7952161168006965, 0.5653171036358579, 0.6500000000000001]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7952161168006965, 0.5653171036358579, 0.9000000000000001]
          orientation: [0, 0, 0.3186511134623506, 0.9478720735886274]
    - primitive_poses:
        - position: [0.7952161168006965, 0.5653171036358579, 0.2000000000000001]
          orientation: [0, 0, 0.3186511134623506, 0.9478720735886274]
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
name: ""