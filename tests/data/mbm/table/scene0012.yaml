name: table12
robot_model_name: panda
world:
  collision_objects:
  - id: table
    header:
      frame_id: panda_link0
    pose:
      position:
        x: 0.5088908072737184
        y: 0.013994703085278615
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
        x: 0.7016008601319013
        y: 0.16713617385129753
        z: 0.225
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    primitives:
    - type: 1
      dimensions:
      - 0.06560491956345146
      - 0.08841066769309161
      - 0.1023508690778118
    primitive_poses:
    - position:
        x: 0.0
        y: 0.0
        z: 0.06
      orientation:
        x: 0.0
        y: 0.0
        z: 0.24989574064370149
        w: 0.9682727502145952
    operation: 0
  - id: block1
    header:
      frame_id: panda_link0
    pose:
      position:
        x: 0.6080656569173905
        y: 0.2573581978346675
        z: 0.225
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    primitives:
    - type: 1
      dimensions:
      - 0.07230414122162124
      - 0.09982099659811197
      - 0.07910052945621127
    primitive_poses:
    - position:
        x: 0.0
        y: 0.0
        z: 0.06
      orientation:
        x: 0.0
        y: 0.0
        z: -0.14853586145537323
        w: 0.9889070218487227
    operation: 0
  - id: block2
    header:
      frame_id: panda_link0
    pose:
      position:
        x: 0.4862373287997831
        y: 0.3933793440668574
        z: 0.225
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    primitives:
    - type: 1
      dimensions:
      - 0.09842357496668935
      - 0.0795209552768392
      - 0.11877630728270797
    primitive_poses:
    - position:
        x: 0.0
        y: 0.0
        z: 0.06
      orientation:
        x: 0.0
        y: 0.0
        z: 0.1489806028925692
        w: 0.9888401185033739
    operation: 0
is_diff: false
