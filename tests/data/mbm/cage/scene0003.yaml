name: cage3
robot_model_name: panda
world:
  collision_objects:
  - id: cage
    header:
      frame_id: panda_link0
    pose:
      position:
        x: 0.4903525913555938
        y: 0.04547518705667909
        z: 0.0
      orientation:
        x: 0.0
        y: 0.0
        z: -0.08658911106363806
        w: 0.9962441095661289
    primitives:
    - type: cylinder
      dimensions:
      - 0.7
      - 0.012
    - type: cylinder
      dimensions:
      - 0.7
      - 0.012
    - type: cylinder
      dimensions:
      - 0.7
      - 0.012
    - type: cylinder
      dimensions:
      - 0.7
      - 0.012
    - type: 1
      dimensions:
      - 0.4
      - 0.024
      - 0.024
    - type: 1
      dimensions:
      - 0.4
      - 0.024
      - 0.024
    - type: 1
      dimensions:
      - 0.024
      - 0.5
      - 0.024
    - type: 1
      dimensions:
      - 0.024
      - 0.5
      - 0.024
    - type: 1
      dimensions:
      - 0.4
      - 0.024
      - 0.024
    - type: 1
      dimensions:
      - 0.4
      - 0.024
      - 0.024
    - type: 1
      dimensions:
      - 0.024
      - 0.5
      - 0.024
    - type: 1
      dimensions:
      - 0.024
      - 0.5
      - 0.024
    primitive_poses:
    - position:
        x: -0.2
        y: -0.25
        z: 0.35
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    - position:
        x: -0.2
        y: 0.25
        z: 0.35
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    - position:
        x: 0.2
        y: -0.25
        z: 0.35
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    - position:
        x: 0.2
        y: 0.25
        z: 0.35
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    - position:
        x: 0.0
        y: -0.25
        z: 0.1
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    - position:
        x: 0.0
        y: 0.25
        z: 0.1
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    - position:
        x: -0.2
        y: 0.0
        z: 0.1
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    - position:
        x: 0.2
        y: 0.0
        z: 0.1
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    - position:
        x: 0.0
        y: -0.25
        z: 0.7
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    - position:
        x: 0.0
        y: 0.25
        z: 0.7
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    - position:
        x: -0.2
        y: 0.0
        z: 0.7
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    - position:
        x: 0.2
        y: 0.0
        z: 0.7
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    operation: 0
is_diff: false
