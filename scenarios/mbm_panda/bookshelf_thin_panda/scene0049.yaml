name: ""
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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
robot_model_name: panda
world:
  collision_objects:
    - primitive_poses:
        - position: [0.7842110092352002, -0.5351148837054132, -0.26]
          orientation: [0, 0, -0.3218364826170615, 0.9467952674452265]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5029482009358665, -0.4087618719448465, 0.74]
          orientation: [0, 0, -0.3218364826170615, 0.9467952674452265]
    - primitive_poses:
        - position: [0.5506002417323557, -0.3467682356378604, -0.26]
          orientation: [0, 0, -0.3218364826170615, 0.9467952674452265]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.3218364826170615, 0.9467952674452265]
          position: [0.5662744914460851, -0.8186426612360835, -0.01000000000000001]
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.3352979593618096, -0.6268689651396082, -0.01000000000000001]
          orientation: [0, 0, -0.3218364826170615, 0.9467952674452265]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8106621419949814, -0.500702886300708, 0.24]
          orientation: [0, 0, -0.3218364826170615, 0.9467952674452265]
    - primitive_poses:
        - position: [0.5922341825103773, -0.2926039367016975, 0.24]
          orientation: [0, 0, -0.3218364826170615, 0.9467952674452265]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can6
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6332553749733791, -0.7315028774302745, 0.49]
          orientation: [0, 0, -0.3218364826170615, 0.9467952674452265]
      id: Can7
    - primitive_poses:
        - orientation: [0, 0, -0.3218364826170615, 0.9467952674452265]
          position: [0.2115117251022872, -0.7879105209308893, 0.49]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can8
    - primitive_poses:
        - position: [0.8810935726505505, -0.4090740615187954, 0.74]
          orientation: [0, 0, -0.3218364826170615, 0.9467952674452265]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.5542074136586052, -1.162518890560039, 0.12]
          orientation: [0, 0, -0.3218364826170615, 0.9467952674452265]
    - id: leg_br
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [1.163633930924709, -0.3696763336466832, 0.12]
          orientation: [0, 0, -0.3218364826170615, 0.9467952674452265]
    - id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.07850187951059176, -0.7968629802003768, 0.12]
          orientation: [0, 0, -0.3218364826170615, 0.9467952674452265]
    - id: leg_fr
      primitive_poses:
        - position: [0.6879283967766953, -0.004020423287021083, 0.12]
          orientation: [0, 0, -0.3218364826170615, 0.9467952674452265]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: shelf_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.6210679052176502, -0.5832696569235301, -0.35]
          orientation: [0, 0, -0.3218364826170615, 0.9467952674452265]
    - primitive_poses:
        - orientation: [0, 0, -0.3218364826170615, 0.9467952674452265]
          position: [0.6210679052176502, -0.5832696569235301, 0.15]
      id: shelf_middle
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.6210679052176502, -0.5832696569235301, -0.09999999999999998]
          orientation: [0, 0, -0.3218364826170615, 0.9467952674452265]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6210679052176502, -0.5832696569235301, 0.4000000000000001]
          orientation: [0, 0, -0.3218364826170615, 0.9467952674452265]
    - primitive_poses:
        - orientation: [0, 0, -0.3218364826170615, 0.9467952674452265]
          position: [0.6210679052176502, -0.5832696569235301, 0.6500000000000001]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_top
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6210679052176502, -0.5832696569235301, 0.9000000000000001]
          orientation: [0, 0, -0.3218364826170615, 0.9467952674452265]
    - primitive_poses:
        - position: [0.6210679052176502, -0.5832696569235301, 0.2000000000000001]
          orientation: [0, 0, -0.3218364826170615, 0.9467952674452265]
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      id: shelf_vert