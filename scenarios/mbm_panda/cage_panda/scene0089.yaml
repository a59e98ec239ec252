robot_model_name: panda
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
    - primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      primitive_poses:
        - position: [0.8353535344046019, 0.2067077411842559, 0.2729602317724069]
          orientation: [0, 0, 0.1724137052825137, 0.9850246262052308]
      id: Cube1
    - primitives:
        - dimensions: [0.7, 0.7, 0.04]
          type: box
      primitive_poses:
        - position: [0.8353535344046019, 0.2067077411842559, 0.1929602317724069]
          orientation: [0, 0, 0.1724137052825137, 0.9850246262052308]
      id: base
    - primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      id: side_back
      primitive_poses:
        - orientation: [0, 0, 0.1724137052825137, 0.9850246262052308]
          position: [1.16454499436613, 0.3255899631032526, 0.5529602317724071]
    - primitives:
        - dimensions: [0.65, 0.65, 0.04]
          type: box
      primitive_poses:
        - position: [0.8823808858276774, 0.2236909157441126, 0.9029602317724069]
          orientation: [0, 0, 0.1724137052825137, 0.9850246262052308]
      id: side_cap
    - id: side_frontA
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - position: [0.5061620744430737, 0.08782551926525908, 0.3529602317724069]
          orientation: [0, 0, 0.1724137052825137, 0.9850246262052308]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      id: side_frontB
      primitive_poses:
        - position: [0.5061620744430737, 0.08782551926525908, 0.6529602317724069]
          orientation: [0, 0, 0.1724137052825137, 0.9850246262052308]
    - primitive_poses:
        - position: [0.9542357563235988, -0.1224837187772722, 0.5529602317724071]
          orientation: [0, 0, 0.1724137052825137, 0.9850246262052308]
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_left
    - id: side_right
      primitive_poses:
        - position: [0.7164713124856052, 0.535899201145784, 0.5529602317724071]
          orientation: [0, 0, 0.1724137052825137, 0.9850246262052308]
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]