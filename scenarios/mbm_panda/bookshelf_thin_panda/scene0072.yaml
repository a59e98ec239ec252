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
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.341242739830232, 0.939975208456668]
          position: [0.606280350693411, 0.8870461503738767, -0.26]
    - id: Can10
      primitive_poses:
        - orientation: [0, 0, 0.341242739830232, 0.939975208456668]
          position: [0.3630598864597295, 0.7102410122191694, 0.74]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.476603220349705, 0.5744698140123732, -0.26]
          orientation: [0, 0, 0.341242739830232, 0.939975208456668]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.035404952871913, 0.3739137680338703, -0.01000000000000001]
          orientation: [0, 0, 0.341242739830232, 0.939975208456668]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7841594779924917, 0.2067046605193255, -0.01000000000000001]
          orientation: [0, 0, 0.341242739830232, 0.939975208456668]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.627829604470081, 0.8612782967669366, 0.24]
          orientation: [0, 0, 0.341242739830232, 0.939975208456668]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5252873738092352, 0.516254984286755, 0.24]
          orientation: [0, 0, 0.341242739830232, 0.939975208456668]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.020596276075794, 0.3916214724281639, 0.49]
          orientation: [0, 0, 0.341242739830232, 0.939975208456668]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8551368357609894, 0.1218323868275964, 0.49]
          orientation: [0, 0, 0.341242739830232, 0.939975208456668]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6602591875568783, 0.8225001210502726, 0.74]
          orientation: [0, 0, 0.341242739830232, 0.939975208456668]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.285421245964755, 0.3867127649222338, 0.12]
          orientation: [0, 0, 0.341242739830232, 0.939975208456668]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.6439018149522611, 1.153819549948547, 0.12]
          orientation: [0, 0, 0.341242739830232, 0.939975208456668]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.8251571749489669, 0.001801106314737538, 0.12]
          orientation: [0, 0, 0.341242739830232, 0.939975208456668]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.1836377439364731, 0.7689078913410506, 0.12]
          orientation: [0, 0, 0.341242739830232, 0.939975208456668]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.734529494950614, 0.5778103281316422, -0.35]
          orientation: [0, 0, 0.341242739830232, 0.939975208456668]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.734529494950614, 0.5778103281316422, 0.15]
          orientation: [0, 0, 0.341242739830232, 0.939975208456668]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.734529494950614, 0.5778103281316422, -0.09999999999999998]
          orientation: [0, 0, 0.341242739830232, 0.939975208456668]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.734529494950614, 0.5778103281316422, 0.4000000000000001]
          orientation: [0, 0, 0.341242739830232, 0.939975208456668]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.734529494950614, 0.5778103281316422, 0.6500000000000001]
          orientation: [0, 0, 0.341242739830232, 0.939975208456668]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.734529494950614, 0.5778103281316422, 0.9000000000000001]
          orientation: [0, 0, 0.341242739830232, 0.939975208456668]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.734529494950614, 0.5778103281316422, 0.2000000000000001]
          orientation: [0, 0, 0.341242739830232, 0.939975208456668]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
robot_model_name: panda