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
        - position: [0.1703610973768389, 1.042034592011047, -0.26]
          orientation: [0, 0, 0.4986379493338913, 0.8668103572778139]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.4986379493338913, 0.8668103572778139]
          position: [0.3400226519555274, 0.5963260675382577, 0.74]
      id: Can10
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.4986379493338913, 0.8668103572778139]
          position: [0.2945482488282566, 0.6227717082361652, -0.26]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6642018204213891, 0.7548415025914955, -0.01000000000000001]
          orientation: [0, 0, 0.4986379493338913, 0.8668103572778139]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4986379493338913, 0.8668103572778139]
          position: [0.5119838109464736, 0.4963220496308052, -0.01000000000000001]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4859469558292085, 0.8585056252071466, 0.24]
          orientation: [0, 0, 0.4986379493338913, 0.8668103572778139]
    - primitive_poses:
        - orientation: [0, 0, 0.4986379493338913, 0.8668103572778139]
          position: [0.2061709511350913, 0.6741675287399389, 0.24]
      id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.8516411476989673, 0.6458361553862311, 0.49]
          orientation: [0, 0, 0.4986379493338913, 0.8668103572778139]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.4986379493338913, 0.8668103572778139]
          position: [0.4611931462042944, 0.5258593624531486, 0.49]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4351170012155965, 0.8880657870555689, 0.74]
          orientation: [0, 0, 0.4986379493338913, 0.8668103572778139]
    - primitive_poses:
        - orientation: [0, 0, 0.4986379493338915, 0.8668103572778139]
          position: [1.082833456115391, 0.7427474882262093, 0.12]
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - position: [0.2183843780866168, 1.245467879194392, 0.12]
          orientation: [0, 0, 0.4986379493338915, 0.8668103572778139]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - orientation: [0, 0, 0.4986379493338915, 0.8668103572778139]
          position: [0.781201221534481, 0.2240780414089449, 0.12]
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fr
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [-0.08324785649429287, 0.7267984323771277, 0.12]
          orientation: [0, 0, 0.4986379493338915, 0.8668103572778139]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.4986379493338915, 0.8668103572778139]
          position: [0.4997927998105489, 0.7347729603016685, -0.35]
    - primitive_poses:
        - position: [0.4997927998105489, 0.7347729603016685, 0.15]
          orientation: [0, 0, 0.4986379493338915, 0.8668103572778139]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4997927998105489, 0.7347729603016685, -0.09999999999999998]
          orientation: [0, 0, 0.4986379493338915, 0.8668103572778139]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_middle_top
      primitive_poses:
        - orientation: [0, 0, 0.4986379493338915, 0.8668103572778139]
          position: [0.4997927998105489, 0.7347729603016685, 0.4000000000000001]
    - primitive_poses:
        - position: [0.4997927998105489, 0.7347729603016685, 0.6500000000000001]
          orientation: [0, 0, 0.4986379493338915, 0.8668103572778139]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.4997927998105489, 0.7347729603016685, 0.9000000000000001]
          orientation: [0, 0, 0.4986379493338915, 0.8668103572778139]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_vert
      primitives:
        - dimensions: [0.62, 0.04, 1.4]
          type: box
      primitive_poses:
        - position: [0.4997927998105489, 0.7347729603016685, 0.2000000000000001]
          orientation: [0, 0, 0.4986379493338915, 0.8668103572778139]
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []