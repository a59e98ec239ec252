name: table11
robot_model_name: panda
world:
  collision_objects:
  - id: table
    header:
      frame_id: panda_link0
    pose:
      position:
        x: 0.57343972112586
        y: 0.04866248437600945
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
        x: 0.7615094017216562
        y: 0.24803274983232632
        z: 0.225
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    primitives:
    - type: 1
      dimensions:
      - 0.07186122273971128
      - 0.05643190091432572
      - 0.05667226282789732
    primitive_poses:
    - position:
        x: 0.0
        y: 0.0
        z: 0.06
      orientation:
        x: 0.0
        y: 0.0
        z: -0.24306423203962693
        w: 0.9700101953603304
    operation: 0
  - id: block1
    header:
      frame_id: panda_link0
    pose:
      position:
        x: 0.7387800423690707
        y: -0.008055574231600582
        z: 0.225
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    primitives:
    - type: 1
      dimensions:
      - 0.08210729300982181
      - 0.08132234376220449
      - 0.049285036751142666
    primitive_poses:
    - position:
        x: 0.0
        y: 0.0
        z: 0.06
      orientation:
        x: 0.0
        y: 0.0
        z: 0.10484517406810633
        w: 0.9944885567338764
    operation: 0
  - id: block2
    header:
      frame_id: panda_link0
    pose:
      position:
        x: 0.37546230448545853
        y: 0.15847281881404401
        z: 0.225
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    primitives:
    - type: 1
      dimensions:
      - 0.058490915648982775
      - 0.11677661696760055
      - 0.09041272982785123
    primitive_poses:
    - position:
        x: 0.0
        y: 0.0
        z: 0.06
      orientation:
        x: 0.0
        y: 0.0
        z: -0.003796220121702924
        w: 0.999992794330433
    operation: 0
is_diff: false
