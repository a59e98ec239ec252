robot_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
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
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.352166096175632, 0.9359375196584522]
          position: [0.4829738226436155, 0.9529314033293993, -0.26]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - id: Can10
      primitive_poses:
        - position: [0.1686981849326351, 0.8563342566403409, 0.74]
          orientation: [0, 0, 0.352166096175632, 0.9359375196584522]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.1865538977765265, 0.8359663484935868, -0.26]
          orientation: [0, 0, 0.352166096175632, 0.9359375196584522]
      id: Can2
    - primitive_poses:
        - position: [0.9351090661348559, 0.4371833517196647, -0.01000000000000001]
          orientation: [0, 0, 0.352166096175632, 0.9359375196584522]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.6273893308912165, 0.3331079250850617, -0.01000000000000001]
          orientation: [0, 0, 0.352166096175632, 0.9359375196584522]
    - primitive_poses:
        - orientation: [0, 0, 0.352166096175632, 0.9359375196584522]
          position: [0.4439828989279968, 0.9974081240148189, 0.24]
      id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.352166096175632, 0.9359375196584522]
          position: [0.2814459215153263, 0.7277235670225183, 0.24]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can6
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can7
      primitive_poses:
        - position: [0.7421323827309918, 0.6573107359579159, 0.49]
          orientation: [0, 0, 0.352166096175632, 0.9359375196584522]
    - primitive_poses:
        - orientation: [0, 0, 0.352166096175632, 0.9359375196584522]
          position: [0.6186423325994143, 0.3430855753376639, 0.49]
      id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.4500232575238182, 0.9905179219753503, 0.74]
          orientation: [0, 0, 0.352166096175632, 0.9359375196584522]
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [1.156432715718445, 0.4881137774894826, 0.12]
          orientation: [0, 0, 0.352166096175632, 0.9359375196584522]
      id: leg_bl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_br
      primitive_poses:
        - position: [0.4972217905936033, 1.240071858898314, 0.12]
          orientation: [0, 0, 0.352166096175632, 0.9359375196584522]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.352166096175632, 0.9359375196584522]
          position: [0.7052578668731465, 0.09258722241457754, 0.12]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_fr
      primitive_poses:
        - position: [0.04604694174830475, 0.8445453038234086, 0.12]
          orientation: [0, 0, 0.352166096175632, 0.9359375196584522]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.352166096175632, 0.9359375196584522]
          position: [0.601239828733375, 0.6663295406564457, -0.35]
    - id: shelf_middle
      primitive_poses:
        - position: [0.601239828733375, 0.6663295406564457, 0.15]
          orientation: [0, 0, 0.352166096175632, 0.9359375196584522]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.352166096175632, 0.9359375196584522]
          position: [0.601239828733375, 0.6663295406564457, -0.09999999999999998]
    - primitive_poses:
        - orientation: [0, 0, 0.352166096175632, 0.9359375196584522]
          position: [0.601239828733375, 0.6663295406564457, 0.4000000000000001]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_middle_top
    - primitive_poses:
        - orientation: [0, 0, 0.352166096175632, 0.9359375196584522]
          position: [0.601239828733375, 0.6663295406564457, 0.6500000000000001]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_top
    - primitive_poses:
        - position: [0.601239828733375, 0.6663295406564457, 0.9000000000000001]
          orientation: [0, 0, 0.352166096175632, 0.9359375196584522]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_top_top
    - primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      id: shelf_vert
      primitive_poses:
        - orientation: [0, 0, 0.352166096175632, 0.9359375196584522]
          position: [0.601239828733375, 0.6663295406564457, 0.2000000000000001]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""
robot_model_name: panda