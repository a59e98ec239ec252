name: shelf_cans7
robot_model_name: panda
world:
  collision_objects:
  - id: shelf
    header:
      frame_id: panda_link0
    pose:
      position:
        x: 0.6240644878415009
        y: -0.017774322356290444
        z: 0.0
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    primitives:
    - type: 1
      dimensions:
      - 0.3
      - 0.8
      - 0.02
    - type: 1
      dimensions:
      - 0.3
      - 0.8
      - 0.02
    - type: 1
      dimensions:
      - 0.3
      - 0.8
      - 0.02
    - type: 1
      dimensions:
      - 0.3
      - 0.02
      - 0.8
    - type: 1
      dimensions:
      - 0.3
      - 0.02
      - 0.8
    primitive_poses:
    - position:
        x: 0.0
        y: 0.0
        z: 0.2
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    - position:
        x: 0.0
        y: 0.0
        z: 0.5
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    - position:
        x: 0.0
        y: 0.0
        z: 0.8
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    - position:
        x: 0.0
        y: -0.4
        z: 0.5
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    - position:
        x: 0.0
        y: 0.4
        z: 0.5
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    operation: 0
  - id: can0
    header:
      frame_id: panda_link0
    pose:
      position:
        x: 0.6695775308263132
        y: 0.2777436404440137
        z: 0.21000000000000002
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    primitives:
    - type: cylinder
      dimensions:
      - 0.12
      - 0.033
    primitive_poses:
    - position:
        x: 0.0
        y: 0.0
        z: 0.06
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    operation: 0
  - id: can1
    header:
      frame_id: panda_link0
    pose:
      position:
        x: 0.6060369848808543
        y: 0.06537817457336403
        z: 0.51
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    primitives:
    - type: cylinder
      dimensions:
      - 0.12
      - 0.033
    primitive_poses:
    - position:
        x: 0.0
        y: 0.0
        z: 0.06
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    operation: 0
  - id: can2
    header:
      frame_id: panda_link0
    pose:
      position:
        x: 0.5932221924476906
        y: -0.10327756550235598
        z: 0.21000000000000002
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    primitives:
    - type: cylinder
      dimensions:
      - 0.12
      - 0.033
    primitive_poses:
    - position:
        x: 0.0
        y: 0.0
        z: 0.06
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    operation: 0
  - id: can3
    header:
      frame_id: panda_link0
    pose:
      position:
        x: 0.5553026765616765
        y: -0.31445017516020923
        z: 0.51
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    primitives:
    - type: cylinder
      dimensions:
      - 0.12
      - 0.033
    primitive_poses:
    - position:
        x: 0.0
        y: 0.0
        z: 0.06
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    operation: 0
  - id: can4
    header:
      frame_id: panda_link0
    pose:
      position:
        x: 0.6690501879860209
        y: -0.2771985516036449
        z: 0.21000000000000002
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    primitives:
    - type: cylinder
      dimensions:
      - 0.12
      - 0.033
    primitive_poses:
    - position:
        x: 0.0
        y: 0.0
        z: 0.06
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    operation: 0
  - id: can5
    header:
      frame_id: panda_link0
    pose:
      position:
        x: 0.6683454782824452
        y: 0.0770590068020705
        z: 0.51
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    primitives:
    - type: cylinder
      dimensions:
      - 0.12
      - 0.033
    primitive_poses:
    - position:
        x: 0.0
        y: 0.0
        z: 0.06
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    operation: 0
is_diff: false
