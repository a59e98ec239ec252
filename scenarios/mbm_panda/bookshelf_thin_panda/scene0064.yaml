fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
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
world:
  collision_objects:
    - id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.4619227804328112, 0.8869201457387361]
          position: [0.1743570021039182, 1.05309023013824, -0.26]
    - id: Can10
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.4619227804328112, 0.8869201457387361]
          position: [0.02579666517961468, 0.7908946506389759, 0.74]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.4619227804328112, 0.8869201457387361]
          position: [0.3035923902918188, 0.5965425322703888, -0.26]
    - primitive_poses:
        - position: [0.7334575251600428, 0.6619309673632161, -0.01000000000000001]
          orientation: [0, 0, 0.4619227804328112, 0.8869201457387361]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can4
      primitive_poses:
        - position: [0.5842794641658136, 0.400167561474647, -0.01000000000000001]
          orientation: [0, 0, 0.4619227804328112, 0.8869201457387361]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.3963361122903566, 0.8977886671610456, 0.24]
          orientation: [0, 0, 0.4619227804328112, 0.8869201457387361]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can5
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.4619227804328112, 0.8869201457387361]
          position: [0.09241790732571853, 0.7442849357694901, 0.24]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4619227804328112, 0.8869201457387361]
          position: [0.7846312559418415, 0.626128677827446, 0.49]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.703726970343421, 0.3165994077527486, 0.49]
          orientation: [0, 0, 0.4619227804328112, 0.8869201457387361]
    - primitive_poses:
        - position: [0.4344134512953767, 0.8711489069758396, 0.74]
          orientation: [0, 0, 0.4619227804328112, 0.8869201457387361]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: leg_bl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.4619227804328112, 0.8869201457387361]
          position: [1.062620479719257, 0.6757289983974959, 0.12]
    - primitive_poses:
        - orientation: [0, 0, 0.4619227804328112, 0.8869201457387361]
          position: [0.2432432402362347, 1.248983688231938, 0.12]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - position: [0.7186676658185915, 0.1841026547076827, 0.12]
          orientation: [0, 0, 0.4619227804328112, 0.8869201457387361]
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - position: [-0.1007095736644305, 0.7573573445421247, 0.12]
          orientation: [0, 0, 0.4619227804328112, 0.8869201457387361]
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - orientation: [0, 0, 0.4619227804328112, 0.8869201457387361]
          position: [0.4809554530274132, 0.7165431714698103, -0.35]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.4809554530274132, 0.7165431714698103, 0.15]
          orientation: [0, 0, 0.4619227804328112, 0.8869201457387361]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.4619227804328112, 0.8869201457387361]
          position: [0.4809554530274132, 0.7165431714698103, -0.09999999999999998]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4809554530274132, 0.7165431714698103, 0.4000000000000001]
          orientation: [0, 0, 0.4619227804328112, 0.8869201457387361]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4809554530274132, 0.7165431714698103, 0.6500000000000001]
          orientation: [0, 0, 0.4619227804328112, 0.8869201457387361]
    - primitive_poses:
        - position: [0.4809554530274132, 0.7165431714698103, 0.9000000000000001]
          orientation: [0, 0, 0.4619227804328112, 0.8869201457387361]
      id: shelf_top_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.4619227804328112, 0.8869201457387361]
          position: [0.4809554530274132, 0.7165431714698103, 0.2000000000000001]
      id: shelf_vert
      primitives:
        - dimensions: [0.62, 0.04, 1.4]
          type: box
name: ""
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]