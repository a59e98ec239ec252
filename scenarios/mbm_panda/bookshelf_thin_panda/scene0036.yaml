world:
  collision_objects:
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.3705967556034593, 0.9287938655784661]
          position: [0.5372033118622304, 0.7227143370096133, -0.26]
    - primitive_poses:
        - position: [0.1396710396122156, 0.7057718965626981, 0.74]
          orientation: [0, 0, 0.3705967556034593, 0.9287938655784661]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can10
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      primitive_poses:
        - position: [0.2612648276201718, 0.5776605037967149, -0.26]
          orientation: [0, 0, 0.3705967556034593, 0.9287938655784661]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
      primitive_poses:
        - orientation: [0, 0, 0.3705967556034593, 0.9287938655784661]
          position: [0.9071480232144749, 0.3329400484197671, -0.01000000000000001]
    - primitive_poses:
        - position: [0.602443577913424, 0.2181940738227909, -0.01000000000000001]
          orientation: [0, 0, 0.3705967556034593, 0.9287938655784661]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5120015489449969, 0.749266951253966, 0.24]
          orientation: [0, 0, 0.3705967556034593, 0.9287938655784661]
      id: Can5
    - id: Can6
      primitive_poses:
        - orientation: [0, 0, 0.3705967556034593, 0.9287938655784661]
          position: [0.3205005798545761, 0.5152496286639023, 0.24]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.8507108740347533, 0.3924023112837434, 0.49]
          orientation: [0, 0, 0.3705967556034593, 0.9287938655784661]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can7
    - primitive_poses:
        - position: [0.6590388061441146, 0.1585652586396662, 0.49]
          orientation: [0, 0, 0.3705967556034593, 0.9287938655784661]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.3705967556034593, 0.9287938655784661]
          position: [0.3801160832226371, 0.8882216707021037, 0.74]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.3705967556034594, 0.9287938655784661]
          position: [1.134494628134139, 0.3839293488682, 0.12]
    - primitive_poses:
        - position: [0.4460786417185893, 1.10924543834058, 0.12]
          orientation: [0, 0, 0.3705967556034594, 0.9287938655784661]
      id: leg_br
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.3705967556034594, 0.9287938655784661]
          position: [0.6993049744507117, -0.02912024298113011, 0.12]
    - primitive_poses:
        - orientation: [0, 0, 0.3705967556034594, 0.9287938655784661]
          position: [0.0108889880351616, 0.6961958464912494, 0.12]
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.3705967556034594, 0.9287938655784661]
          position: [0.5726918080846506, 0.5400625976797248, -0.35]
    - primitive_poses:
        - position: [0.5726918080846506, 0.5400625976797248, 0.15]
          orientation: [0, 0, 0.3705967556034594, 0.9287938655784661]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.3705967556034594, 0.9287938655784661]
          position: [0.5726918080846506, 0.5400625976797248, -0.09999999999999998]
    - id: shelf_middle_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.3705967556034594, 0.9287938655784661]
          position: [0.5726918080846506, 0.5400625976797248, 0.4000000000000001]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.3705967556034594, 0.9287938655784661]
          position: [0.5726918080846506, 0.5400625976797248, 0.6500000000000001]
    - primitive_poses:
        - orientation: [0, 0, 0.3705967556034594, 0.9287938655784661]
          position: [0.5726918080846506, 0.5400625976797248, 0.9000000000000001]
      id: shelf_top_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.3705967556034594, 0.9287938655784661]
          position: [0.5726918080846506, 0.5400625976797248, 0.2000000000000001]
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
robot_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_model_name: panda
name: ""