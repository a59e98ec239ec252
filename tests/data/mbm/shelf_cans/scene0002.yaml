name: shelf_cans2
robot_model_name: panda
world:
  collision_objects:
  - id: shelf
    header:
      frame_id: panda_link0
    pose:
      position:
        x: 0.6243000230811558
        y: -0.03943940084931029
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
        x: 0.5734244228816843
        y: -0.1992252263282423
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
        x: 0.6312740316266855
        y: 0.2382838721639325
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
        x: 0.5897785295467066
        y: -0.06560227072338513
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
        x: 0.6423726687848551
        y: 0.24605063162288537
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
        x: 0.6968482908091838
        y: -0.09974446428528215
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
        x: 0.6039594426743391
        y: -0.0820524740473275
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
