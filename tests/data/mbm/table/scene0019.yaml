name: table19
robot_model_name: panda
world:
  collision_objects:
  - id: table
    header:
      frame_id: panda_link0
    pose:
      position:
        x: 0.5231833307380801
        y: -0.09481381523409649
        z: 0.0
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    primitives:
    - type: 1
      dimensions:
      - 0.6
      - 1.0
      - 0.05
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
    operation: 0
  - id: block0
    header:
      frame_id: panda_link0
    pose:
      position:
        x: 0.3758785115207213
        y: -0.4228991436253445
        z: 0.225
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    primitives:
    - type: 1
      dimensions:
      - 0.07900927920250211
      - 0.06598191980191759
      - 0.1025006862047346
    primitive_poses:
    - position:
        x: 0.0
        y: 0.0
        z: 0.06
      orientation:
        x: 0.0
        y: 0.0
        z: 0.07158387364201331
        w: 0.9974345838371579
    operation: 0
  - id: block1
    header:
      frame_id: panda_link0
    pose:
      position:
        x: 0.6134068326102455
        y: -0.12136579056650987
        z: 0.225
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    primitives:
    - type: 1
      dimensions:
      - 0.08269419898749128
      - 0.10560795670867942
      - 0.11380301227742784
    primitive_poses:
    - position:
        x: 0.0
        y: 0.0
        z: 0.06
      orientation:
        x: 0.0
        y: 0.0
        z: -0.45399946948050685
        w: 0.8910019538202025
    operation: 0
  - id: block2
    header:
      frame_id: panda_link0
    pose:
      position:
        x: 0.6212046748262772
        y: -0.366414164851211
        z: 0.225
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    primitives:
    - type: 1
      dimensions:
      - 0.09210824958736696
      - 0.08660453378030855
      - 0.053357578771571566
    primitive_poses:
    - position:
        x: 0.0
        y: 0.0
        z: 0.06
      orientation:
        x: 0.0
        y: 0.0
        z: 0.16881983455572525
        w: 0.9856469263689598
    operation: 0
is_diff: false
