name: ""
robot_model_name: panda
world:
  collision_objects:
    - primitive_poses:
        - position: [0.7755957097721744, -0.233486144667941, 0.3504338301795911]
          orientation: [0, 0, -0.08468822519898829, 0.996407499225415]
      primitives:
        - dimensions: [0.07000000000000001, 0.07000000000000001, 0.07000000000000001]
          type: box
      id: Cube1
    - id: base
      primitive_poses:
        - position: [0.7755957097721744, -0.233486144667941, 0.2704338301795911]
          orientation: [0, 0, -0.08468822519898829, 0.996407499225415]
      primitives:
        - type: box
          dimensions: [0.7, 0.7, 0.04]
    - primitives:
        - dimensions: [0.04, 0.7, 0.7]
          type: box
      id: side_back
      primitive_poses:
        - position: [1.120575242931026, -0.2925549325469949, 0.6304338301795912]
          orientation: [0, 0, -0.08468822519898829, 0.996407499225415]
    - primitive_poses:
        - position: [0.8248785002234389, -0.2419245429363773, 0.9804338301795911]
          orientation: [0, 0, -0.08468822519898829, 0.996407499225415]
      id: side_cap
      primitives:
        - type: box
          dimensions: [0.65, 0.65, 0.04]
    - primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - position: [0.4306161766133225, -0.1744173567888871, 0.430433830179591]
          orientation: [0, 0, -0.08468822519898829, 0.996407499225415]
      id: side_frontA
    - id: side_frontB
      primitives:
        - type: box
          dimensions: [0.04, 0.7, 0.04]
      primitive_poses:
        - orientation: [0, 0, -0.08468822519898829, 0.996407499225415]
          position: [0.4306161766133225, -0.1744173567888871, 0.7304338301795911]
    - primitives:
        - dimensions: [0.7, 0.04, 0.7]
          type: box
      primitive_poses:
        - orientation: [0, 0, -0.08468822519898829, 0.996407499225415]
          position: [0.7165269218931205, -0.5784656778267928, 0.6304338301795912]
      id: side_left
    - primitive_poses:
        - position: [0.8346644976512283, 0.1114933884909108, 0.6304338301795912]
          orientation: [0, 0, -0.08468822519898829, 0.996407499225415]
      id: side_right
      primitives:
        - type: box
          dimensions: [0.7, 0.04, 0.7]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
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