robot_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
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
world:
  collision_objects:
    - primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      id: Cube1
      primitive_poses:
        - orientation: [0, 0, 0.04061988676344716, 0.999174671816357]
          position: [0.7430390704591512, -0.01455667427207477, 0.3353464220033825]
    - id: base
      primitive_poses:
        - orientation: [0, 0, 0.04061988676344716, 0.999174671816357]
          position: [0.7430390704591512, -0.01455667427207477, 0.2553464220033825]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.7]
      primitive_poses:
        - orientation: [0, 0, 0.04061988676344716, 0.999174671816357]
          position: [1.091884087818678, 0.01385377914618464, 0.6153464220033825]
      id: side_back
    - primitive_poses:
        - orientation: [0, 0, 0.04061988676344716, 0.999174671816357]
          position: [0.7928740729390836, -0.01049803806946628, 0.9653464220033824]
      id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
    - id: side_frontA
      primitives:
        - dimensions: [0.04, 0.7, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.04061988676344716, 0.999174671816357]
          position: [0.3941940530996239, -0.0429671276903342, 0.4153464220033825]
    - id: side_frontB
      primitive_poses:
        - orientation: [0, 0, 0.04061988676344716, 0.999174671816357]
          position: [0.3941940530996239, -0.0429671276903342, 0.7153464220033824]
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
    - id: side_left
      primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.04061988676344716, 0.999174671816357]
          position: [0.7714495238774106, -0.3634016916316021, 0.6153464220033825]
    - primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
      id: side_right
      primitive_poses:
        - position: [0.7146286170408918, 0.3342883430874525, 0.6153464220033825]
          orientation: [0, 0, 0.04061988676344716, 0.999174671816357]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_model_name: panda