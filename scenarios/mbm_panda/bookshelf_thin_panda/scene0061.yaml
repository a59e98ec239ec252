world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.682527490607989, 0.7308599213011761]
          position: [0.02049264972998485, 0.9146677496259754, -0.26]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, 0.682527490607989, 0.7308599213011761]
          position: [-0.2092429002439222, 0.6296958465325087, 0.74]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can10
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.682527490607989, 0.7308599213011761]
          position: [-0.07275912536244541, 0.6203504745922194, -0.26]
    - id: Can3
      primitive_poses:
        - position: [0.4074142528518083, 0.8881742979607755, -0.01000000000000001]
          orientation: [0, 0, 0.682527490607989, 0.7308599213011761]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.682527490607989, 0.7308599213011761]
          position: [0.2473917830334605, 0.5984289727977428, -0.01000000000000001]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.682527490607989, 0.7308599213011761]
          position: [-0.1220740268436373, 0.9244296324580442, 0.24]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [-0.3737302638297069, 0.6409586914642352, 0.24]
          orientation: [0, 0, 0.682527490607989, 0.7308599213011761]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.682527490607989, 0.7308599213011761]
          position: [0.2169134893272678, 0.9012183428781436, 0.49]
      id: Can7
    - primitive_poses:
        - orientation: [0, 0, 0.682527490607989, 0.7308599213011761]
          position: [0.2336266023570409, 0.5993715077866683, 0.49]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [-0.3126515160978062, 0.9374789309704377, 0.74]
          orientation: [0, 0, 0.682527490607989, 0.7308599213011761]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can9
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.682527490607989, 0.7308599213011762]
          position: [0.5974274870022258, 1.075631934079186, 0.12]
    - primitive_poses:
        - orientation: [0, 0, 0.682527490607989, 0.7308599213011762]
          position: [-0.4002364891410625, 1.143944383207909, 0.12]
      id: leg_br
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.682527490607989, 0.7308599213011762]
          position: [0.5564400175249922, 0.4770335483932137, 0.12]
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fr
      primitive_poses:
        - orientation: [0, 0, 0.682527490607989, 0.7308599213011762]
          position: [-0.4412239586182961, 0.5453459975219365, 0.12]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.682527490607989, 0.7308599213011762]
          position: [0.07810176419196482, 0.8104889658005615, -0.35]
    - primitive_poses:
        - position: [0.07810176419196482, 0.8104889658005615, 0.15]
          orientation: [0, 0, 0.682527490607989, 0.7308599213011762]
      id: shelf_middle
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.682527490607989, 0.7308599213011762]
          position: [0.07810176419196482, 0.8104889658005615, -0.09999999999999998]
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_middle_top
      primitive_poses:
        - orientation: [0, 0, 0.682527490607989, 0.7308599213011762]
          position: [0.07810176419196482, 0.8104889658005615, 0.4000000000000001]
    - primitive_poses:
        - position: [0.07810176419196482, 0.8104889658005615, 0.6500000000000001]
          orientation: [0, 0, 0.682527490607989, 0.7308599213011762]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.07810176419196482, 0.8104889658005615, 0.9000000000000001]
          orientation: [0, 0, 0.682527490607989, 0.7308599213011762]
    - primitives:
        - dimensions: [0.62, 0.04, 1.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.682527490607989, 0.7308599213011762]
          position: [0.07810176419196482, 0.8104889658005615, 0.2000000000000001]
      id: shelf_vert
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
name: ""
robot_model_name: panda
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
robot_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]