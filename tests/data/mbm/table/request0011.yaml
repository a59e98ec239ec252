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
    - -1.7062504342916258
    - 0.772797031221812
    - 0.9759189869086238
    - -1.3410622910931704
    - 0.24135402061978217
    - 1.0215898444247946
    - 2.400960965355352
    - 0.035
    - 0.035
goal_constraints:
- joint_constraints:
  - joint_name: panda_joint1
    position: 0.9141250918359956
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
  - joint_name: panda_joint2
    position: 1.01731770515849
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
  - joint_name: panda_joint3
    position: -0.7290887735368505
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
  - joint_name: panda_joint4
    position: -0.6013974945808029
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
  - joint_name: panda_joint5
    position: -2.6510385337652873
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
  - joint_name: panda_joint6
    position: 1.9950879312112484
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
  - joint_name: panda_joint7
    position: 0.13911677304719428
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
