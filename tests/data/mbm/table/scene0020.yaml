name: table20
robot_model_name: panda
world:
  collision_objects:
  - id: table
    header:
      frame_id: panda_link0
    pose:
      position:
        x: 0.5608007624677526
        y: -0.006432978808333961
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
        x: 0.6145423587563144
        y: 0.05567642198749792
        z: 0.225
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    primitives:
    - type: 1
      dimensions:
      - 0.08913710191623583
      - 0.07645972830639977
      - 0.04008008642536337
    primitive_poses:
    - position:
        x: 0.0
        y: 0.0
        z: 0.06
      orientation:
        x: 0.0
        y: 0.0
        z: -0.041530649785433575
        w: 0.9991372303784899
    operation: 0
  - id: block1
    header:
      frame_id: panda_link0
    pose:
      position:
        x: 0.7100133397912178
        y: 0.09565936887566237
        z: 0.225
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    primitives:
    - type: 1
      dimensions:
      - 0.05929355292493274
      - 0.06578298975044355
      - 0.07012208484285497
    primitive_poses:
    - position:
        x: 0.0
        y: 0.0
        z: 0.06
      orientation:
        x: 0.0
        y: 0.0
        z: -0.24509634552709447
        w: 0.9694987268734617
    operation: 0
  - id: block2
    header:
      frame_id: panda_link0
    pose:
      position:
        x: 0.388410388925679
        y: 0.3269300861482711
        z: 0.225
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    primitives:
    - type: 1
      dimensions:
      - 0.1067311646627829
      - 0.0592861833053942
      - 0.09553324883782699
    primitive_poses:
    - position:
        x: 0.0
        y: 0.0
        z: 0.06
      orientation:
        x: 0.0
        y: 0.0
        z: -0.3764874738095162
        w: 0.9264217085455894
    operation: 0
is_diff: false
