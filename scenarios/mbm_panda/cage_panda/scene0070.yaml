world:
  collision_objects:
    - primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      id: Cube1
      primitive_poses:
        - position: [0.7789270844777808, 0.257658763847588, 0.2466945659078561]
          orientation: [0, 0, 0.219897133838196, 0.9755230650936689]
    - primitive_poses:
        - orientation: [0, 0, 0.219897133838196, 0.9755230650936689]
          position: [0.7789270844777808, 0.257658763847588, 0.1666945659078561]
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      id: base
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      id: side_back
      primitive_poses:
        - orientation: [0, 0, 0.219897133838196, 0.9755230650936689]
          position: [1.095078759848603, 0.4078190720525927, 0.5266945659078561]
    - primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.219897133838196, 0.9755230650936689]
          position: [0.8240916095307553, 0.2791102364483029, 0.876694565907856]
      id: side_cap
    - primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      id: side_frontA
      primitive_poses:
        - orientation: [0, 0, 0.219897133838196, 0.9755230650936689]
          position: [0.4627754091069581, 0.1074984556425832, 0.3266945659078561]
    - id: side_frontB
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - position: [0.4627754091069581, 0.1074984556425832, 0.626694565907856]
          orientation: [0, 0, 0.219897133838196, 0.9755230650936689]
    - id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.219897133838196, 0.9755230650936689]
          position: [0.9290873926827856, -0.05849291152323458, 0.5266945659078561]
    - primitive_poses:
        - orientation: [0, 0, 0.219897133838196, 0.9755230650936689]
          position: [0.628766776272776, 0.5738104392184106, 0.5266945659078561]
      id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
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
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []