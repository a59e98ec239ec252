robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - position: [0.5979239581327804, -0.9037825659570394, -0.26]
          orientation: [0, 0, -0.6146265590423258, 0.7888182255246075]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can10
      primitive_poses:
        - position: [0.413130409862992, -0.6409847412222545, 0.74]
          orientation: [0, 0, -0.6146265590423258, 0.7888182255246075]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
      primitive_poses:
        - orientation: [0, 0, -0.6146265590423258, 0.7888182255246075]
          position: [0.6047824664664172, -0.5926657416204119, -0.26]
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.6146265590423258, 0.7888182255246075]
          position: [0.08083659978605029, -1.034149775706183, -0.01000000000000001]
    - primitive_poses:
        - position: [0.1505930970678541, -0.7071752144018172, -0.01000000000000001]
          orientation: [0, 0, -0.6146265590423258, 0.7888182255246075]
      id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.3871387818142135, -0.9569253760636184, 0.24]
          orientation: [0, 0, -0.6146265590423258, 0.7888182255246075]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5208191832866065, -0.613834425737012, 0.24]
          orientation: [0, 0, -0.6146265590423258, 0.7888182255246075]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.02347329353109935, -1.048612117625261, 0.49]
          orientation: [0, 0, -0.6146265590423258, 0.7888182255246075]
      id: Can7
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.03543388225030643, -0.7362089652184424, 0.49]
          orientation: [0, 0, -0.6146265590423258, 0.7888182255246075]
      id: Can8
    - id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.5692555545595794, -0.911010396460864, 0.74]
          orientation: [0, 0, -0.6146265590423258, 0.7888182255246075]
    - primitive_poses:
        - position: [-0.1506710660847838, -1.298775551317066, 0.12]
          orientation: [0, 0, -0.6146265590423258, 0.7888182255246075]
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.8189861972433418, -1.054307165477485, 0.12]
          orientation: [0, 0, -0.6146265590423258, 0.7888182255246075]
    - id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.6146265590423258, 0.7888182255246075]
          position: [-0.2973520975885325, -0.7169811933201913, 0.12]
    - id: leg_fr
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.672305165739593, -0.47251280748061, 0.12]
          orientation: [0, 0, -0.6146265590423258, 0.7888182255246075]
    - primitive_poses:
        - orientation: [0, 0, -0.6146265590423258, 0.7888182255246075]
          position: [0.2608170498274046, -0.8856441793988383, -0.35]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, -0.6146265590423258, 0.7888182255246075]
          position: [0.2608170498274046, -0.8856441793988383, 0.15]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_middle_bottom
      primitive_poses:
        - position: [0.2608170498274046, -0.8856441793988383, -0.09999999999999998]
          orientation: [0, 0, -0.6146265590423258, 0.7888182255246075]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.6146265590423258, 0.7888182255246075]
          position: [0.2608170498274046, -0.8856441793988383, 0.4000000000000001]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_top
      primitive_poses:
        - position: [0.2608170498274046, -0.8856441793988383, 0.6500000000000001]
          orientation: [0, 0, -0.6146265590423258, 0.7888182255246075]
    - id: shelf_top_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.2608170498274046, -0.8856441793988383, 0.9000000000000001]
          orientation: [0, 0, -0.6146265590423258, 0.7888182255246075]
    - primitive_poses:
        - orientation: [0, 0, -0.6146265590423258, 0.7888182255246075]
          position: [0.2608170498274046, -0.8856441793988383, 0.2000000000000001]
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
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
robot_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
name: ""