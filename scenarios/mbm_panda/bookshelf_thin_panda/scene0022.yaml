name: ""
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.2882407543741871, 0.9575579708392592]
          position: [0.7524147651780035, 0.6366923800159219, -0.26]
    - id: Can10
      primitive_poses:
        - position: [0.4326209920457845, 0.5762865209975003, 0.74]
          orientation: [0, 0, 0.2882407543741871, 0.9575579708392592]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
      primitive_poses:
        - position: [0.4640419707098765, 0.5288241828604452, -0.26]
          orientation: [0, 0, 0.2882407543741871, 0.9575579708392592]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8998023665009726, 0.4140589526493022, -0.01000000000000001]
          orientation: [0, 0, 0.2882407543741871, 0.9575579708392592]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8559030883298024, -0.06309388137527541, -0.01000000000000001]
          orientation: [0, 0, 0.2882407543741871, 0.9575579708392592]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6311539987482717, 0.8198604334548041, 0.24]
          orientation: [0, 0, 0.2882407543741871, 0.9575579708392592]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5223640377923098, 0.4407269374400836, 0.24]
          orientation: [0, 0, 0.2882407543741871, 0.9575579708392592]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9109145549572426, 0.3972736560615515, 0.49]
          orientation: [0, 0, 0.2882407543741871, 0.9575579708392592]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.696826942586144, 0.1771954456867513, 0.49]
          orientation: [0, 0, 0.2882407543741871, 0.9575579708392592]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8345788514846844, 0.5125810438064469, 0.74]
          orientation: [0, 0, 0.2882407543741871, 0.9575579708392592]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.311225466852156, 0.1549012693268582, 0.12]
          orientation: [0, 0, 0.2882407543741871, 0.9575579708392592]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7592110031087078, 0.9887358043624572, 0.12]
          orientation: [0, 0, 0.2882407543741871, 0.9575579708392592]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.8109247458307962, -0.1763074089192105, 0.12]
          orientation: [0, 0, 0.2882407543741871, 0.9575579708392592]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.2589102820873484, 0.6575271261163886, 0.12]
          orientation: [0, 0, 0.2882407543741871, 0.9575579708392592]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7850678744697521, 0.4062141977216234, -0.35]
          orientation: [0, 0, 0.2882407543741871, 0.9575579708392592]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7850678744697521, 0.4062141977216234, 0.15]
          orientation: [0, 0, 0.2882407543741871, 0.9575579708392592]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7850678744697521, 0.4062141977216234, -0.09999999999999998]
          orientation: [0, 0, 0.2882407543741871, 0.9575579708392592]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7850678744697521, 0.4062141977216234, 0.4000000000000001]
          orientation: [0, 0, 0.2882407543741871, 0.9575579708392592]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7850678744697521, 0.4062141977216234, 0.6500000000000001]
          orientation: [0, 0, 0.2882407543741871, 0.9575579708392592]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7850678744697521, 0.4062141977216234, 0.9000000000000001]
          orientation: [0, 0, 0.2882407543741871, 0.9575579708392592]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.7850678744697521, 0.4062141977216234, 0.2000000000000001]
          orientation: [0, 0, 0.2882407543741871, 0.9575579708392592]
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
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
robot_model_name: panda