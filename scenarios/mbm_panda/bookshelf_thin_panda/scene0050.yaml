world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.6040691635138613, 0.7969318952656268]
          position: [0.1846840288495529, 0.9309978390732264, -0.26]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.6040691635138613, 0.7969318952656268]
          position: [0.03906632722154317, 0.6602740196523621, 0.74]
      id: Can10
    - id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.6040691635138613, 0.7969318952656268]
          position: [-0.133744195718656, 0.7087714905330047, -0.26]
    - primitive_poses:
        - orientation: [0, 0, 0.6040691635138613, 0.7969318952656268]
          position: [0.4387101164739702, 0.8597080670276206, -0.01000000000000001]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.6040691635138613, 0.7969318952656268]
          position: [0.5995774461469288, 0.5029724201556285, -0.01000000000000001]
    - primitive_poses:
        - position: [0.0373941684524607, 0.9723332021870443, 0.24]
          orientation: [0, 0, 0.6040691635138613, 0.7969318952656268]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
    - primitive_poses:
        - position: [-0.09847534854225157, 0.6988736564206491, 0.24]
          orientation: [0, 0, 0.6040691635138613, 0.7969318952656268]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can6
    - primitive_poses:
        - orientation: [0, 0, 0.6040691635138613, 0.7969318952656268]
          position: [0.3017861282409058, 0.8981343562327775, 0.49]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can7
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.6040691635138613, 0.7969318952656268]
          position: [0.3813479561666735, 0.5642162504244445, 0.49]
      id: Can8
    - id: Can9
      primitive_poses:
        - orientation: [0, 0, 0.6040691635138613, 0.7969318952656268]
          position: [0.1361269439312452, 0.9446248785139288, 0.74]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7886235619250473, 0.9692351138400784, 0.12]
          orientation: [0, 0, 0.6040691635138613, 0.7969318952656268]
    - id: leg_br
      primitive_poses:
        - orientation: [0, 0, 0.6040691635138613, 0.7969318952656268]
          position: [-0.1741804047761993, 1.239436005223406, 0.12]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - orientation: [0, 0, 0.6040691635138613, 0.7969318952656268]
          position: [0.6265030270950507, 0.3915527338193304, 0.12]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_fl
    - id: leg_fr
      primitive_poses:
        - orientation: [0, 0, 0.6040691635138613, 0.7969318952656268]
          position: [-0.3363009396061959, 0.6617536252026582, 0.12]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: shelf_bottom
      primitive_poses:
        - position: [0.2261613111594257, 0.8154943695213683, -0.35]
          orientation: [0, 0, 0.6040691635138613, 0.7969318952656268]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.6040691635138613, 0.7969318952656268]
          position: [0.2261613111594257, 0.8154943695213683, 0.15]
      id: shelf_middle
    - id: shelf_middle_bottom
      primitive_poses:
        - position: [0.2261613111594257, 0.8154943695213683, -0.09999999999999998]
          orientation: [0, 0, 0.6040691635138613, 0.7969318952656268]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.2261613111594257, 0.8154943695213683, 0.4000000000000001]
          orientation: [0, 0, 0.6040691635138613, 0.7969318952656268]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top
      primitive_poses:
        - orientation: [0, 0, 0.6040691635138613, 0.7969318952656268]
          position: [0.2261613111594257, 0.8154943695213683, 0.6500000000000001]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top_top
      primitive_poses:
        - position: [0.2261613111594257, 0.8154943695213683, 0.9000000000000001]
          orientation: [0, 0, 0.6040691635138613, 0.7969318952656268]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitives:
        - dimensions: [0.62, 0.04, 1.4]
          type: box
      id: shelf_vert
      primitive_poses:
        - orientation: [0, 0, 0.6040691635138613, 0.7969318952656268]
          position: [0.2261613111594257, 0.8154943695213683, 0.2000000000000001]
robot_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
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
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world