robot_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - id: Cube1
      primitive_poses:
        - orientation: [0, 0, 0.1583491448207596, 0.9873831821205656]
          position: [0.6704749090656779, 0.3281469232661514, 0.2747637678022199]
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
    - id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.1583491448207596, 0.9873831821205656]
          position: [0.6704749090656779, 0.3281469232661514, 0.1947637678022199]
    - id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      primitive_poses:
        - position: [1.002922792899852, 0.4375928210155857, 0.55476376780222]
          orientation: [0, 0, 0.1583491448207596, 0.9873831821205656]
    - id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.1583491448207596, 0.9873831821205656]
          position: [0.7179674638991312, 0.3437820515160706, 0.9047637678022199]
    - primitive_poses:
        - orientation: [0, 0, 0.1583491448207596, 0.9873831821205656]
          position: [0.3380270252315041, 0.2187010255167171, 0.3547637678022199]
      id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - position: [0.3380270252315041, 0.2187010255167171, 0.6547637678022199]
          orientation: [0, 0, 0.1583491448207596, 0.9873831821205656]
      id: side_frontB
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.1583491448207596, 0.9873831821205656]
          position: [0.7799208068151122, -0.004300960568022427, 0.55476376780222]
      id: side_left
    - id: side_right
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - position: [0.5610290113162435, 0.6605948071003253, 0.55476376780222]
          orientation: [0, 0, 0.1583491448207596, 0.9873831821205656]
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
name: ""
robot_model_name: panda