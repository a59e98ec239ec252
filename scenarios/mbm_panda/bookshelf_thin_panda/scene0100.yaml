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
robot_model_name: panda
name: ""
world:
  collision_objects:
    - primitive_poses:
        - position: [0.6567174653580505, -0.7578721635219934, -0.26]
          orientation: [0, 0, -0.4435604138565271, 0.8962444751625677]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.4435604138565271, 0.8962444751625677]
          position: [0.5211320147801035, -0.4839788703766238, 0.74]
    - id: Can2
      primitive_poses:
        - position: [0.5637948324634259, -0.4514344133751597, -0.26]
          orientation: [0, 0, -0.4435604138565271, 0.8962444751625677]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.4209519795544357, -0.937721037361484, -0.01000000000000001]
          orientation: [0, 0, -0.4435604138565271, 0.8962444751625677]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
    - primitive_poses:
        - orientation: [0, 0, -0.4435604138565271, 0.8962444751625677]
          position: [0.08555515238251174, -0.8162497619608092, -0.01000000000000001]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
      primitive_poses:
        - position: [0.8177153909168745, -0.6350581922422128, 0.24]
          orientation: [0, 0, -0.4435604138565271, 0.8962444751625677]
    - id: Can6
      primitive_poses:
        - position: [0.6059091471895297, -0.4193083706246923, 0.24]
          orientation: [0, 0, -0.4435604138565271, 0.8962444751625677]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.2481777782834313, -1.069518299463668, 0.49]
          orientation: [0, 0, -0.4435604138565271, 0.8962444751625677]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, -0.4435604138565271, 0.8962444751625677]
          position: [0.2926537777582112, -0.6582688156803548, 0.49]
      id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can9
      primitive_poses:
        - position: [0.7881003481650231, -0.6576494212742071, 0.74]
          orientation: [0, 0, -0.4435604138565271, 0.8962444751625677]
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_bl
      primitive_poses:
        - orientation: [0, 0, -0.4435604138565271, 0.8962444751625677]
          position: [0.3290892901815465, -1.259344527958261, 0.12]
    - id: leg_br
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [1.124166430821015, -0.6528362094394083, 0.12]
          orientation: [0, 0, -0.4435604138565271, 0.8962444751625677]
    - id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.4435604138565271, 0.8962444751625677]
          position: [-0.03481570092976508, -0.7822982435745798, 0.12]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7602614397097038, -0.1757899250557269, 0.12]
          orientation: [0, 0, -0.4435604138565271, 0.8962444751625677]
      id: leg_fr
    - id: shelf_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.5446753649456253, -0.7175672265069941, -0.35]
          orientation: [0, 0, -0.4435604138565271, 0.8962444751625677]
    - primitive_poses:
        - orientation: [0, 0, -0.4435604138565271, 0.8962444751625677]
          position: [0.5446753649456253, -0.7175672265069941, 0.15]
      id: shelf_middle
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.5446753649456253, -0.7175672265069941, -0.09999999999999998]
          orientation: [0, 0, -0.4435604138565271, 0.8962444751625677]
      id: shelf_middle_bottom
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.4435604138565271, 0.8962444751625677]
          position: [0.5446753649456253, -0.7175672265069941, 0.4000000000000001]
    - id: shelf_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.5446753649456253, -0.7175672265069941, 0.6500000000000001]
          orientation: [0, 0, -0.4435604138565271, 0.8962444751625677]
    - primitive_poses:
        - position: [0.5446753649456253, -0.7175672265069941, 0.9000000000000001]
          orientation: [0, 0, -0.4435604138565271, 0.8962444751625677]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitives:
        - dimensions: [0.62, 0.04, 1.4]
          type: box
      id: shelf_vert
      primitive_poses:
        - position: [0.5446753649456253, -0.7175672265069941, 0.2000000000000001]
          orientation: [0, 0, -0.4435604138565271, 0.8962444751625677]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]