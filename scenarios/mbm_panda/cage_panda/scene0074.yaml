fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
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
world:
  collision_objects:
    - id: Cube1
      primitive_poses:
        - orientation: [0, 0, 0.1726490719976076, 0.9849833998288321]
          position: [0.8489270833914911, 0.1870611272545404, 0.3140983837487726]
      primitives:
        - type: box
          dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
    - id: base
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.1726490719976076, 0.9849833998288321]
          position: [0.8489270833914911, 0.1870611272545404, 0.2340983837487726]
    - id: side_back
      primitive_poses:
        - orientation: [0, 0, 0.1726490719976076, 0.9849833998288321]
          position: [1.178061691948346, 0.3061006561939879, 0.5940983837487727]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
      id: side_cap
      primitive_poses:
        - position: [0.8959463131853276, 0.2040667742458901, 0.9440983837487725]
          orientation: [0, 0, 0.1726490719976076, 0.9849833998288321]
    - primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      id: side_frontA
      primitive_poses:
        - position: [0.5197924748346356, 0.068021598315093, 0.3940983837487725]
          orientation: [0, 0, 0.1726490719976076, 0.9849833998288321]
    - id: side_frontB
      primitive_poses:
        - orientation: [0, 0, 0.1726490719976076, 0.9849833998288321]
          position: [0.5197924748346356, 0.068021598315093, 0.6940983837487725]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [0.9679666123309386, -0.142073481302315, 0.5940983837487727]
          orientation: [0, 0, 0.1726490719976076, 0.9849833998288321]
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_right
      primitive_poses:
        - orientation: [0, 0, 0.1726490719976076, 0.9849833998288321]
          position: [0.7298875544520437, 0.5161957358113959, 0.5940983837487727]
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
robot_model_name: panda