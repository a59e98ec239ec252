name: ""
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9138340695241419, 0.4974084607051228, -0.26]
          orientation: [0, 0, 0.1387986856557503, 0.9903206172044668]
      id: Can1
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6421733866640272, 0.3562481260557161, 0.74]
          orientation: [0, 0, 0.1387986856557503, 0.9903206172044668]
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.584879857893345, 0.5566261418701789, -0.26]
          orientation: [0, 0, 0.1387986856557503, 0.9903206172044668]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9703496535651135, 0.2997512237412127, -0.01000000000000001]
          orientation: [0, 0, 0.1387986856557503, 0.9903206172044668]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7012044292679142, 0.1497933406336203, -0.01000000000000001]
          orientation: [0, 0, 0.1387986856557503, 0.9903206172044668]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9230307330135975, 0.4652441094830802, 0.24]
          orientation: [0, 0, 0.1387986856557503, 0.9903206172044668]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5426918270433204, 0.7041742872581627, 0.24]
          orientation: [0, 0, 0.1387986856557503, 0.9903206172044668]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.061614274156963, -0.01943706821144692, 0.49]
          orientation: [0, 0, 0.1387986856557503, 0.9903206172044668]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7581818287652519, -0.04947904671122601, 0.49]
          orientation: [0, 0, 0.1387986856557503, 0.9903206172044668]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8291764093012799, 0.7934896123278256, 0.74]
          orientation: [0, 0, 0.1387986856557503, 0.9903206172044668]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.280844429001946, -0.05866142650931513, 0.12]
          orientation: [0, 0, 0.1387986856557503, 0.9903206172044668]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.005934028910403, 0.9028084232111573, 0.12]
          orientation: [0, 0, 0.1387986856557503, 0.9903206172044668]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.703962519169662, -0.2236076665642408, 0.12]
          orientation: [0, 0, 0.1387986856557503, 0.9903206172044668]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.4290521190781193, 0.7378621831562316, 0.12]
          orientation: [0, 0, 0.1387986856557503, 0.9903206172044668]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8549482740400324, 0.3396003783234582, -0.35]
          orientation: [0, 0, 0.1387986856557503, 0.9903206172044668]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8549482740400324, 0.3396003783234582, 0.15]
          orientation: [0, 0, 0.1387986856557503, 0.9903206172044668]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8549482740400324, 0.3396003783234582, -0.09999999999999998]
          orientation: [0, 0, 0.1387986856557503, 0.9903206172044668]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8549482740400324, 0.3396003783234582, 0.4000000000000001]
          orientation: [0, 0, 0.1387986856557503, 0.9903206172044668]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8549482740400324, 0.3396003783234582, 0.6500000000000001]
          orientation: [0, 0, 0.1387986856557503, 0.9903206172044668]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8549482740400324, 0.3396003783234582, 0.9000000000000001]
          orientation: [0, 0, 0.1387986856557503, 0.9903206172044668]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.8549482740400324, 0.3396003783234582, 0.2000000000000001]
          orientation: [0, 0, 0.1387986856557503, 0.9903206172044668]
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
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world