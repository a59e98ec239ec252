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
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_model_name: panda
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.4281511958947828, 0.9037071170760289]
          position: [0.7625658567142372, -0.6804150010158098, -0.26]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.789996315989393, -0.2702901400560268, 0.74]
          orientation: [0, 0, -0.4281511958947828, 0.9037071170760289]
      id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.7564499943791099, -0.2977469239739821, -0.26]
          orientation: [0, 0, -0.4281511958947828, 0.9037071170760289]
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.5679166930800772, -0.8397302334815828, -0.01000000000000001]
          orientation: [0, 0, -0.4281511958947828, 0.9037071170760289]
    - primitive_poses:
        - orientation: [0, 0, -0.4281511958947828, 0.9037071170760289]
          position: [0.2004393766699633, -0.7528270237798936, -0.01000000000000001]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.4281511958947828, 0.9037071170760289]
          position: [0.6841421609416518, -0.7446027380169147, 0.24]
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.7557648360049829, -0.2983077081233303, 0.24]
          orientation: [0, 0, -0.4281511958947828, 0.9037071170760289]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.4281511958947828, 0.9037071170760289]
          position: [0.539997828841537, -0.8625810912160817, 0.49]
    - primitive_poses:
        - position: [0.2528579197337398, -0.7099238218456773, 0.49]
          orientation: [0, 0, -0.4281511958947828, 0.9037071170760289]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.4281511958947828, 0.9037071170760289]
          position: [0.9469689352064474, -0.529485920361723, 0.74]
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: leg_bl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.4281511958947828, 0.9037071170760289]
          position: [0.3836071616678911, -1.249031914886277, 0.12]
    - primitive_poses:
        - orientation: [0, 0, -0.4281511958947828, 0.9037071170760289]
          position: [1.157453727497348, -0.6156588079785427, 0.12]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.4281511958947828, 0.9037071170760289]
          position: [0.003583297523250262, -0.7847239753886035, 0.12]
      id: leg_fl
    - id: leg_fr
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.4281511958947828, 0.9037071170760289]
          position: [0.7774298633527067, -0.1513508684808688, 0.12]
    - id: shelf_bottom
      primitive_poses:
        - orientation: [0, 0, -0.4281511958947828, 0.9037071170760289]
          position: [0.580518512510299, -0.7001913916835731, -0.35]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.4281511958947828, 0.9037071170760289]
          position: [0.580518512510299, -0.7001913916835731, 0.15]
    - id: shelf_middle_bottom
      primitive_poses:
        - orientation: [0, 0, -0.4281511958947828, 0.9037071170760289]
          position: [0.580518512510299, -0.7001913916835731, -0.09999999999999998]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.4281511958947828, 0.9037071170760289]
          position: [0.580518512510299, -0.7001913916835731, 0.4000000000000001]
      id: shelf_middle_top
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.4281511958947828, 0.9037071170760289]
          position: [0.580518512510299, -0.7001913916835731, 0.6500000000000001]
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.4281511958947828, 0.9037071170760289]
          position: [0.580518512510299, -0.7001913916835731, 0.9000000000000001]
      id: shelf_top_top
    - id: shelf_vert
      primitives:
        - dimensions: [0.62, 0.04, 1.4]
          type: box
      primitive_poses:
        - position: [0.580518512510299, -0.7001913916835731, 0.2000000000000001]
          orientation: [0, 0, -0.4281511958947828, 0.9037071170760289]
name: ""
robot_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]