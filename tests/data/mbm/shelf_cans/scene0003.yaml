name: shelf_cans3
robot_model_name: panda
world:
  collision_objects:
  - id: shelf
    header:
      frame_id: panda_link0
    pose:
      position:
        x: 0.5747209051655026
        y: -0.04700633762945811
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
        x: 0.6398230756635793
        y: -0.27793695701690885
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
        x: 0.5542740547063856
        y: -0.27655370957419484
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
        x: 0.6038505641795535
        y: -0.3349664446238995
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
        x: 0.6298494135235481
        y: -0.26548621225223307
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
        x: 0.6316264073333309
        y: -0.0006581685521483485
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
        x: 0.5564815808186654
        y: -0.05796139494795644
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
