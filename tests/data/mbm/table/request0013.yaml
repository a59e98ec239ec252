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
    - 1.0850352953000968
    - -0.30696256780173514
    - -0.7751818778624475
    - -2.3815033729401476
    - -0.0061501243397747984
    - 3.137542386306267
    - -2.660553948150825
    - 0.035
    - 0.035
goal_constraints:
- joint_constraints:
  - joint_name: panda_joint1
    position: 2.8676527777573555
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
  - joint_name: panda_joint2
    position: -0.6943093406688061
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
  - joint_name: panda_joint3
    position: 2.813508642663535
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
  - joint_name: panda_joint4
    position: -1.2781294297701578
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
  - joint_name: panda_joint5
    position: 1.645592636509797
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
  - joint_name: panda_joint6
    position: 1.0323518357296402
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
  - joint_name: panda_joint7
    position: 0.3442758505964987
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
