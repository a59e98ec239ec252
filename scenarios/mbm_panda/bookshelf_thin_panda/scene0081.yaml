name: ""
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
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.590685171844154, -0.825597976561655, -0.26]
          orientation: [0, 0, -0.5088458252235477, 0.8608576689282419]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, -0.5088458252235477, 0.8608576689282419]
          position: [0.5788753642951057, -0.4896659777255996, 0.74]
      id: Can10
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
      primitive_poses:
        - position: [0.4055596518658173, -0.5850496880736431, -0.26]
          orientation: [0, 0, -0.5088458252235477, 0.8608576689282419]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.1055078477113225, -1.092613659697747, -0.01000000000000001]
          orientation: [0, 0, -0.5088458252235477, 0.8608576689282419]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.0492467011121346, -0.7811453034773083, -0.01000000000000001]
          orientation: [0, 0, -0.5088458252235477, 0.8608576689282419]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.747834922727256, -0.7391111479331391, 0.24]
          orientation: [0, 0, -0.5088458252235477, 0.8608576689282419]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5435466172943797, -0.5091090329664879, 0.24]
          orientation: [0, 0, -0.5088458252235477, 0.8608576689282419]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2792308554646144, -0.9970057957593199, 0.49]
          orientation: [0, 0, -0.5088458252235477, 0.8608576689282419]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.04558576046605972, -0.8333360247914935, 0.49]
          orientation: [0, 0, -0.5088458252235477, 0.8608576689282419]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6580166882857833, -0.7885423064695209, 0.74]
          orientation: [0, 0, -0.5088458252235477, 0.8608576689282419]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.1236093780891578, -1.310939201671229, 0.12]
          orientation: [0, 0, -0.5088458252235478, 0.8608576689282419]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.9996970399807797, -0.8287873493660958, 0.12]
          orientation: [0, 0, -0.5088458252235478, 0.8608576689282419]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.1656817332939222, -0.7852866045362559, 0.12]
          orientation: [0, 0, -0.5088458252235478, 0.8608576689282419]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7104059285976997, -0.3031347522311226, 0.12]
          orientation: [0, 0, -0.5088458252235478, 0.8608576689282419]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4170076533434288, -0.8070369769511758, -0.35]
          orientation: [0, 0, -0.5088458252235478, 0.8608576689282419]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4170076533434288, -0.8070369769511758, 0.15]
          orientation: [0, 0, -0.5088458252235478, 0.8608576689282419]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4170076533434288, -0.8070369769511758, -0.09999999999999998]
          orientation: [0, 0, -0.5088458252235478, 0.8608576689282419]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4170076533434288, -0.8070369769511758, 0.4000000000000001]
          orientation: [0, 0, -0.5088458252235478, 0.8608576689282419]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4170076533434288, -0.8070369769511758, 0.6500000000000001]
          orientation: [0, 0, -0.5088458252235478, 0.8608576689282419]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4170076533434288, -0.8070369769511758, 0.9000000000000001]
          orientation: [0, 0, -0.5088458252235478, 0.8608576689282419]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.4170076533434288, -0.8070369769511758, 0.2000000000000001]
          orientation: [0, 0, -0.5088458252235478, 0.8608576689282419]
robot_model_name: panda