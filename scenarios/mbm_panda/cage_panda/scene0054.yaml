robot_model_name: panda
world:
  collision_objects:
    - primitive_poses:
        - position: [0.7308266818946711, -0.2731214069252849, 0.2891937599399961]
          orientation: [0, 0, -0.1135978578667969, 0.9935268122643067]
      id: Cube1
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
    - primitive_poses:
        - position: [0.7308266818946711, -0.2731214069252849, 0.2091937599399961]
          orientation: [0, 0, -0.1135978578667969, 0.9935268122643067]
      id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
    - id: side_back
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      primitive_poses:
        - position: [1.071793550576324, -0.3521251692498015, 0.5691937599399961]
          orientation: [0, 0, -0.1135978578667969, 0.9935268122643067]
    - primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
      id: side_cap
      primitive_poses:
        - position: [0.7795362345634786, -0.2844076586859301, 0.919193759939996]
          orientation: [0, 0, -0.1135978578667969, 0.9935268122643067]
    - primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      id: side_frontA
      primitive_poses:
        - orientation: [0, 0, -0.1135978578667969, 0.9935268122643067]
          position: [0.3898598132130186, -0.1941176446007681, 0.369193759939996]
    - primitive_poses:
        - orientation: [0, 0, -0.1135978578667969, 0.9935268122643067]
          position: [0.3898598132130186, -0.1941176446007681, 0.669193759939996]
      id: side_frontB
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_left
      primitive_poses:
        - orientation: [0, 0, -0.1135978578667969, 0.9935268122643067]
          position: [0.6518229195701545, -0.6140882756069374, 0.5691937599399961]
    - primitive_poses:
        - position: [0.8098304442191878, 0.06784546175636763, 0.5691937599399961]
          orientation: [0, 0, -0.1135978578667969, 0.9935268122643067]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      id: side_right
name: ""
robot_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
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