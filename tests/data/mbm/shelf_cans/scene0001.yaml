name: shelf_cans1
robot_model_name: panda
world:
  collision_objects:
  - id: shelf
    header:
      frame_id: panda_link0
    pose:
      position:
        x: 0.636480136770318
        y: -0.0467709103873365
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
        x: 0.6890313184142429
        y: -0.25720163653812433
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
        x: 0.6385288754001683
        y: -0.26521914797503254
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
        x: 0.6667259735352989
        y: 0.1582777242000309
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
        x: 0.6245615763551142
        y: 0.22738469168468317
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
        x: 0.6885334017918857
        y: -0.1438417229043909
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
        x: 0.6486018244414402
        y: 0.10521020843774964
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
