fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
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
name: ""
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, -0.03681719460503483, 0.9993220172604099]
          position: [0.838688884876208, 0.03801736540433071, 0.3335859522193813]
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      id: Cube1
    - id: base
      primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.03681719460503483, 0.9993220172604099]
          position: [0.838688884876208, 0.03801736540433071, 0.2535859522193812]
    - primitive_poses:
        - position: [1.187740030803198, 0.01226280217652996, 0.6135859522193813]
          orientation: [0, 0, -0.03681719460503483, 0.9993220172604099]
      id: side_back
      primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
    - primitive_poses:
        - position: [0.8885533342943495, 0.03433814208607346, 0.9635859522193811]
          orientation: [0, 0, -0.03681719460503483, 0.9993220172604099]
      id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
    - primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      id: side_frontA
      primitive_poses:
        - orientation: [0, 0, -0.03681719460503483, 0.9993220172604099]
          position: [0.4896377389492174, 0.06377192863213145, 0.4135859522193812]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      id: side_frontB
      primitive_poses:
        - position: [0.4896377389492174, 0.06377192863213145, 0.7135859522193811]
          orientation: [0, 0, -0.03681719460503483, 0.9993220172604099]
    - primitive_poses:
        - position: [0.8129343216484071, -0.3110337805226598, 0.6135859522193813]
          orientation: [0, 0, -0.03681719460503483, 0.9993220172604099]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_left
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_right
      primitive_poses:
        - orientation: [0, 0, -0.03681719460503483, 0.9993220172604099]
          position: [0.8644434481040086, 0.3870685113313212, 0.6135859522193813]