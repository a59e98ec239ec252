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
    - -2.121759005457915
    - -0.09642999309976741
    - 2.3401763899144385
    - -2.293141245351562
    - 1.52114610507082
    - 2.6304440725643286
    - -0.7744151227928553
    - 0.035
    - 0.035
goal_constraints:
- joint_constraints:
  - joint_name: panda_joint1
    position: 1.1579672494870032
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
  - joint_name: panda_joint2
    position: 1.4834035875033522
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
  - joint_name: panda_joint3
    position: -1.6736062203539357
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
  - joint_name: panda_joint4
    position: -2.2895323520261335
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
  - joint_name: panda_joint5
    position: -0.6378497731100699
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
  - joint_name: panda_joint6
    position: 0.727922235572328
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
  - joint_name: panda_joint7
    position: -0.5752484596900538
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
