robot_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
world:
  collision_objects:
    - primitive_poses:
        - position: [0.8238135030439441, -0.07875452625049889, 0.278237306432828]
          orientation: [0, 0, 0.009530233639798861, 0.999954586292183]
      id: Cube1
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.009530233639798861, 0.999954586292183]
          position: [0.8238135030439441, -0.07875452625049889, 0.198237306432828]
      id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - primitive_poses:
        - position: [1.173749925296683, -0.07208366566491185, 0.5582373064328281]
          orientation: [0, 0, 0.009530233639798861, 0.999954586292183]
      id: side_back
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
    - primitive_poses:
        - position: [0.8738044205086211, -0.07780154616684361, 0.908237306432828]
          orientation: [0, 0, 0.009530233639798861, 0.999954586292183]
      id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      id: side_frontA
      primitive_poses:
        - orientation: [0, 0, 0.009530233639798861, 0.999954586292183]
          position: [0.4738770807912044, -0.08542538683608594, 0.358237306432828]
    - primitive_poses:
        - orientation: [0, 0, 0.009530233639798861, 0.999954586292183]
          position: [0.4738770807912044, -0.08542538683608594, 0.658237306432828]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      id: side_frontB
    - primitive_poses:
        - orientation: [0, 0, 0.009530233639798861, 0.999954586292183]
          position: [0.8304843636295312, -0.4286909485032385, 0.5582373064328281]
      id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
    - id: side_right
      primitive_poses:
        - position: [0.817142642458357, 0.2711818960022406, 0.5582373064328281]
          orientation: [0, 0, 0.009530233639798861, 0.999954586292183]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box