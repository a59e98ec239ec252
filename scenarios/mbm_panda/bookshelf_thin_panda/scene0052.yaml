robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
name: ""
world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - position: [0.3573475551898089, 0.9202569710704467, -0.26]
          orientation: [0, 0, 0.5304046787609836, 0.8477445822583934]
    - primitive_poses:
        - orientation: [0, 0, 0.5304046787609836, 0.8477445822583934]
          position: [0.1630464835900185, 0.6811541889681918, 0.74]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can10
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.2189567018953177, 0.6539641540783666, -0.26]
          orientation: [0, 0, 0.5304046787609836, 0.8477445822583934]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.5304046787609836, 0.8477445822583934]
          position: [0.5218698234507766, 0.8402471562322721, -0.01000000000000001]
    - primitive_poses:
        - position: [0.5476019807698114, 0.4941386897924065, -0.01000000000000001]
          orientation: [0, 0, 0.5304046787609836, 0.8477445822583934]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.3480087504196395, 0.9247985814455596, 0.24]
          orientation: [0, 0, 0.5304046787609836, 0.8477445822583934]
      id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.5304046787609836, 0.8477445822583934]
          position: [0.1118071088493075, 0.7060727178017793, 0.24]
      id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can7
      primitive_poses:
        - orientation: [0, 0, 0.5304046787609836, 0.8477445822583934]
          position: [0.5490395814579957, 0.8270340676313576, 0.49]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.676023812441954, 0.4316850956262419, 0.49]
          orientation: [0, 0, 0.5304046787609836, 0.8477445822583934]
      id: Can8
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.5304046787609836, 0.8477445822583934]
          position: [0.2021276096477683, 0.9957429173395002, 0.74]
    - primitive_poses:
        - position: [1.007911015862383, 0.8262738749705592, 0.12]
          orientation: [0, 0, 0.5304046787609836, 0.8477445822583933]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_bl
    - primitive_poses:
        - position: [0.1086156302141284, 1.263615628467475, 0.12]
          orientation: [0, 0, 0.5304046787609836, 0.8477445822583933]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.7455059637642337, 0.2866966435816063, 0.12]
          orientation: [0, 0, 0.5304046787609836, 0.8477445822583933]
    - primitive_poses:
        - orientation: [0, 0, 0.5304046787609836, 0.8477445822583933]
          position: [-0.153789421884021, 0.724038397078522, 0.12]
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_bottom
      primitive_poses:
        - position: [0.4270607969891812, 0.7751561360245406, -0.35]
          orientation: [0, 0, 0.5304046787609836, 0.8477445822583933]
    - id: shelf_middle
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.4270607969891812, 0.7751561360245406, 0.15]
          orientation: [0, 0, 0.5304046787609836, 0.8477445822583933]
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_middle_bottom
      primitive_poses:
        - position: [0.4270607969891812, 0.7751561360245406, -0.09999999999999998]
          orientation: [0, 0, 0.5304046787609836, 0.8477445822583933]
    - primitive_poses:
        - position: [0.4270607969891812, 0.7751561360245406, 0.4000000000000001]
          orientation: [0, 0, 0.5304046787609836, 0.8477445822583933]
      id: shelf_middle_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.4270607969891812, 0.7751561360245406, 0.6500000000000001]
          orientation: [0, 0, 0.5304046787609836, 0.8477445822583933]
      id: shelf_top
    - id: shelf_top_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.4270607969891812, 0.7751561360245406, 0.9000000000000001]
          orientation: [0, 0, 0.5304046787609836, 0.8477445822583933]
    - id: shelf_vert
      primitive_poses:
        - orientation: [0, 0, 0.5304046787609836, 0.8477445822583933]
          position: [0.4270607969891812, 0.7751561360245406, 0.2000000000000001]
      primitives:
        - dimensions: [0.62, 0.04, 1.4]
          type: box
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