name: table3
robot_model_name: panda
world:
  collision_objects:
  - id: table
    header:
      frame_id: panda_link0
    pose:
      position:
        x: 0.5563038220356372
        y: -0.0016432240783066654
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
        x: 0.6023866215998395
        y: -0.20314145203602013
        z: 0.225
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    primitives:
    - type: 1
      dimensions:
      - 0.08420907432892241
      - 0.09379094547290229
      - 0.05528902247221903
    primitive_poses:
    - position:
        x: 0.0
        y: 0.0
        z: 0.06
      orientation:
        x: 0.0
        y: 0.0
        z: 0.47094974369922066
        w: 0.8821600415512133
    operation: 0
  - id: block1
    header:
      frame_id: panda_link0
    pose:
      position:
        x: 0.65488761376746
        y: 0.362621789363197
        z: 0.225
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    primitives:
    - type: 1
      dimensions:
      - 0.06351570969506035
      - 0.07547943012758604
      - 0.060915084358241195
    primitive_poses:
    - position:
        x: 0.0
        y: 0.0
        z: 0.06
      orientation:
        x: 0.0
        y: 0.0
        z: -0.4379421735929785
        w: 0.8990031438146685
    operation: 0
  - id: block2
    header:
      frame_id: panda_link0
    pose:
      position:
        x: 0.36297455734386563
        y: -0.20424495115050825
        z: 0.225
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
    primitives:
    - type: 1
      dimensions:
      - 0.108901002580022
      - 0.05309553284802018
      - 0.09516980801512527
    primitive_poses:
    - position:
        x: 0.0
        y: 0.0
        z: 0.06
      orientation:
        x: 0.0
        y: 0.0
        z: -0.2480028060322463
        w: 0.9687593138649724
    operation: 0
is_diff: false
