name: ""
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.5827985275610049, 0.8126166847122477]
          position: [0.2268467119538525, 1.013461148717779, -0.26]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can10
      primitive_poses:
        - orientation: [0, 0, 0.5827985275610049, 0.8126166847122477]
          position: [0.07629619624143906, 0.7477051882282402, 0.74]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
      primitive_poses:
        - position: [0.04139939605180892, 0.7595203377283206, -0.26]
          orientation: [0, 0, 0.5827985275610049, 0.8126166847122477]
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.5827985275610049, 0.8126166847122477]
          position: [0.4682456673485401, 0.9317297369077345, -0.01000000000000001]
    - primitive_poses:
        - orientation: [0, 0, 0.5827985275610049, 0.8126166847122477]
          position: [0.3422422953673294, 0.657662751584741, -0.01000000000000001]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.09186522721585533, 1.05916237098618, 0.24]
          orientation: [0, 0, 0.5827985275610049, 0.8126166847122477]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [-0.02310649545887841, 0.7813603559446963, 0.24]
          orientation: [0, 0, 0.5827985275610049, 0.8126166847122477]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.6096639805409454, 0.8838491718319145, 0.49]
          orientation: [0, 0, 0.5827985275610049, 0.8126166847122477]
      id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.5827985275610049, 0.8126166847122477]
          position: [0.6737607663258686, 0.5454192142080051, 0.49]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can9
      primitive_poses:
        - position: [-0.05364258673265473, 1.108427534722952, 0.74]
          orientation: [0, 0, 0.5827985275610049, 0.8126166847122477]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.8945502855801946, 0.998546375078661, 0.12]
          orientation: [0, 0, 0.5827985275610049, 0.8126166847122477]
      id: leg_bl
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.05263332906341212, 1.31923812762411, 0.12]
          orientation: [0, 0, 0.5827985275610049, 0.8126166847122477]
    - primitive_poses:
        - position: [0.7021352340529251, 0.4302362062924969, 0.12]
          orientation: [0, 0, 0.5827985275610049, 0.8126166847122477]
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_fr
      primitive_poses:
        - orientation: [0, 0, 0.5827985275610049, 0.8126166847122477]
          position: [-0.2450483805906816, 0.7509279588379461, 0.12]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_bottom
      primitive_poses:
        - orientation: [0, 0, 0.5827985275610049, 0.8126166847122477]
          position: [0.3247509524947565, 0.8747371669583035, -0.35]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.5827985275610049, 0.8126166847122477]
          position: [0.3247509524947565, 0.8747371669583035, 0.15]
      id: shelf_middle
    - primitive_poses:
        - position: [0.3247509524947565, 0.8747371669583035, -0.09999999999999998]
          orientation: [0, 0, 0.5827985275610049, 0.8126166847122477]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.5827985275610049, 0.8126166847122477]
          position: [0.3247509524947565, 0.8747371669583035, 0.4000000000000001]
      id: shelf_middle_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.3247509524947565, 0.8747371669583035, 0.6500000000000001]
          orientation: [0, 0, 0.5827985275610049, 0.8126166847122477]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.3247509524947565, 0.8747371669583035, 0.9000000000000001]
          orientation: [0, 0, 0.5827985275610049, 0.8126166847122477]
    - primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.3247509524947565, 0.8747371669583035, 0.2000000000000001]
          orientation: [0, 0, 0.5827985275610049, 0.8126166847122477]
      id: shelf_vert
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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