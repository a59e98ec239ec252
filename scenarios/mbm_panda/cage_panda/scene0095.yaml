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
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
world:
  collision_objects:
    - primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      primitive_poses:
        - position: [0.7766396272904834, 0.1052693106544268, 0.3566165602142559]
          orientation: [0, 0, 0.004204758312083703, 0.9999911599646953]
      id: Cube1
    - id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.004204758312083703, 0.9999911599646953]
          position: [0.7766396272904834, 0.1052693106544268, 0.2766165602142558]
    - primitive_poses:
        - position: [1.126627251295759, 0.108212615453737, 0.6366165602142559]
          orientation: [0, 0, 0.004204758312083703, 0.9999911599646953]
      id: side_back
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
    - primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
      id: side_cap
      primitive_poses:
        - orientation: [0, 0, 0.004204758312083703, 0.9999911599646953]
          position: [0.826637859291237, 0.105689782768614, 0.9866165602142558]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      id: side_frontA
      primitive_poses:
        - position: [0.4266520032852075, 0.1023260058551165, 0.4366165602142558]
          orientation: [0, 0, 0.004204758312083703, 0.9999911599646953]
    - id: side_frontB
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [0.4266520032852075, 0.1023260058551165, 0.7366165602142558]
          orientation: [0, 0, 0.004204758312083703, 0.9999911599646953]
    - id: side_left
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      primitive_poses:
        - position: [0.7795829320897937, -0.244718313350849, 0.6366165602142559]
          orientation: [0, 0, 0.004204758312083703, 0.9999911599646953]
    - primitive_poses:
        - orientation: [0, 0, 0.004204758312083703, 0.9999911599646953]
          position: [0.7736963224911731, 0.4552569346597026, 0.6366165602142559]
      id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
robot_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]