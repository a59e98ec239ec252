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
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.1647470993316957, 0.9499611921576405, -0.26]
          orientation: [0, 0, 0.5910919354706586, 0.8066041927869894]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.5910919354706586, 0.8066041927869894]
          position: [-0.2231444457157237, 0.7578808612122404, 0.74]
      id: Can10
    - primitive_poses:
        - orientation: [0, 0, 0.5910919354706586, 0.8066041927869894]
          position: [-0.04374146662687788, 0.7012088163281169, -0.26]
      id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.423159017551376, 0.8683308206759853, -0.01000000000000001]
          orientation: [0, 0, 0.5910919354706586, 0.8066041927869894]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4711321337347067, 0.5385641381988221, -0.01000000000000001]
          orientation: [0, 0, 0.5910919354706586, 0.8066041927869894]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.05704933391761411, 0.9839821021027537, 0.24]
          orientation: [0, 0, 0.5910919354706586, 0.8066041927869894]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.09418737692517773, 0.717144298041773, 0.24]
          orientation: [0, 0, 0.5910919354706586, 0.8066041927869894]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3958173945433302, 0.8769678326932127, 0.49]
          orientation: [0, 0, 0.5910919354706586, 0.8066041927869894]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4882529491972074, 0.5331558020202845, 0.49]
          orientation: [0, 0, 0.5910919354706586, 0.8066041927869894]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2268045103494564, 0.9303577251447024, 0.74]
          orientation: [0, 0, 0.5910919354706586, 0.8066041927869894]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.8297965317355176, 0.9496186624389115, 0.12]
          orientation: [0, 0, 0.5910919354706586, 0.8066041927869894]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.1237579352109021, 1.250839310082013, 0.12]
          orientation: [0, 0, 0.5910919354706586, 0.8066041927869894]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.6490641431496568, 0.3774859822710597, 0.12]
          orientation: [0, 0, 0.5910919354706586, 0.8066041927869894]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.3044903237967629, 0.6787066299141611, 0.12]
          orientation: [0, 0, 0.5910919354706586, 0.8066041927869894]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2626531039693774, 0.8141626461765363, -0.35]
          orientation: [0, 0, 0.5910919354706586, 0.8066041927869894]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2626531039693774, 0.8141626461765363, 0.15]
          orientation: [0, 0, 0.5910919354706586, 0.8066041927869894]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2626531039693774, 0.8141626461765363, -0.09999999999999998]
          orientation: [0, 0, 0.5910919354706586, 0.8066041927869894]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2626531039693774, 0.8141626461765363, 0.4000000000000001]
          orientation: [0, 0, 0.5910919354706586, 0.8066041927869894]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2626531039693774, 0.8141626461765363, 0.6500000000000001]
          orientation: [0, 0, 0.5910919354706586, 0.8066041927869894]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.2626531039693774, 0.8141626461765363, 0.9000000000000001]
          orientation: [0, 0, 0.5910919354706586, 0.8066041927869894]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.2626531039693774, 0.8141626461765363, 0.2000000000000001]
          orientation: [0, 0, 0.5910919354706586, 0.8066041927869894]
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
name: ""
robot_model_name: panda