group_name: panda_arm
num_planning_attempts: 1
allowed_planning_time: 1.0
start_state:
  joint_state:
    name:
    - panda_joint1
    - panda_joint2
    - panda_joint3
    - panda_joint4
    - panda_joint5
    - panda_joint6
    - panda_joint7
    - panda_finger_joint1
    - panda_finger_joint2
    position:
    - -2.265233320212583
    - 1.6883158921499275
    - 1.175089394597356
    - -1.2266409615571805
    - 0.3517733521525894
    - 0.8675622251081784
    - -1.989007320874089
    - 0.035
    - 0.035
goal_constraints:
- joint_constraints:
  - joint_name: panda_joint1
    position: -1.1257132043979805
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
  - joint_name: panda_joint2
    position: 1.6029745250663865
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
  - joint_name: panda_joint3
    position: -1.174092382877249
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
  - joint_name: panda_joint4
    position: -1.6272317832063465
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
  - joint_name: panda_joint5
    position: -0.13038579357170033
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
  - joint_name: panda_joint6
    position: 0.14836496234604435
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
  - joint_name: panda_joint7
    position: -2.283842890691879
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
