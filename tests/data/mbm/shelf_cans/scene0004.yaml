name: shelf_cans4
robot_model_name: panda
world:
  collision_objects:
  - id: shelf
    header:
      frame_id: panda_link0
    pose:
      position:
        x: 0.6188580641637599
        y: -0.06612201816580102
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
        x: 0.5750313111633366
        y: 0.06506564487174418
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
        x: 0.6729575261496514
        y: -0.1485662545569684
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
        x: 0.6202562733197072
        y: 0.2058976886945593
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
        x: 0.6417733187457204
        y: 0.2252293173025696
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
        x: 0.6586233930884354
        y: 0.022833064501484618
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
        x: 0.6034313172655623
        y: -0.10299701957275628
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
