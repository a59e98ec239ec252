robot_model_name: panda
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
name: ""
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
      primitive_poses:
        - orientation: [0, 0, -0.0343587454567779, 0.999409563997982]
          position: [0.946657261931149, 0.08008440138036019, -0.26]
    - primitive_poses:
        - position: [0.662113540748579, 0.3149245836368334, 0.74]
          orientation: [0, 0, -0.0343587454567779, 0.999409563997982]
      id: Can10
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.6538302404206358, 0.1945967740436195, -0.26]
          orientation: [0, 0, -0.0343587454567779, 0.999409563997982]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.0343587454567779, 0.999409563997982]
          position: [0.9109661389950002, -0.4383846236218084, -0.01000000000000001]
    - primitive_poses:
        - orientation: [0, 0, -0.0343587454567779, 0.999409563997982]
          position: [0.6152996094632853, -0.3651205175897825, -0.01000000000000001]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can5
      primitive_poses:
        - position: [0.9420008824835375, 0.01244325384453751, 0.24]
          orientation: [0, 0, -0.0343587454567779, 0.999409563997982]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6584317325719991, 0.2614405983060436, 0.24]
          orientation: [0, 0, -0.0343587454567779, 0.999409563997982]
    - primitive_poses:
        - orientation: [0, 0, -0.0343587454567779, 0.999409563997982]
          position: [0.9219696941232266, -0.2785408857518791, 0.49]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.6105415734167404, -0.4342383852004638, 0.49]
          orientation: [0, 0, -0.0343587454567779, 0.999409563997982]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9462145565428289, 0.07365341764650303, 0.74]
          orientation: [0, 0, -0.0343587454567779, 0.999409563997982]
    - primitive_poses:
        - position: [1.096639337055011, -0.6533794946071172, 0.12]
          orientation: [0, 0, -0.0343587454567779, 0.999409563997982]
      id: leg_bl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: leg_br
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [1.165316254687963, 0.3442594586141555, 0.12]
          orientation: [0, 0, -0.0343587454567779, 0.999409563997982]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.4980559651222472, -0.6121733440273459, 0.12]
          orientation: [0, 0, -0.0343587454567779, 0.999409563997982]
    - id: leg_fr
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.5667328827551992, 0.3854656091939268, 0.12]
          orientation: [0, 0, -0.0343587454567779, 0.999409563997982]
    - id: shelf_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.8316861099051051, -0.1339569427065952, -0.35]
          orientation: [0, 0, -0.0343587454567779, 0.999409563997982]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.0343587454567779, 0.999409563997982]
          position: [0.8316861099051051, -0.1339569427065952, 0.15]
    - id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.8316861099051051, -0.1339569427065952, -0.09999999999999998]
          orientation: [0, 0, -0.0343587454567779, 0.999409563997982]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8316861099051051, -0.1339569427065952, 0.4000000000000001]
          orientation: [0, 0, -0.0343587454567779, 0.999409563997982]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.8316861099051051, -0.1339569427065952, 0.6500000000000001]
          orientation: [0, 0, -0.0343587454567779, 0.999409563997982]
    - id: shelf_top_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.0343587454567779, 0.999409563997982]
          position: [0.8316861099051051, -0.1339569427065952, 0.9000000000000001]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - orientation: [0, 0, -0.0343587454567779, 0.999409563997982]
          position: [0.8316861099051051, -0.1339569427065952, 0.2000000000000001]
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