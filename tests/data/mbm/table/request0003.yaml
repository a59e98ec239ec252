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
    - -2.5073003881994858
    - -0.46958466643470653
    - 2.5899422083899837
    - -1.5642615677731675
    - 0.33139580115196754
    - 2.267559152204753
    - 0.389276049125042
    - 0.035
    - 0.035
goal_constraints:
- joint_constraints:
  - joint_name: panda_joint1
    position: -0.9107434773749714
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
  - joint_name: panda_joint2
    position: 1.11875378489583
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
  - joint_name: panda_joint3
    position: -0.5901173388134939
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
  - joint_name: panda_joint4
    position: -0.7169938614004874
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
  - joint_name: panda_joint5
    position: -2.8191347985946393
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
  - joint_name: panda_joint6
    position: 3.750004465888304
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
  - joint_name: panda_joint7
    position: 2.638086641608257
    tolerance_above: 0.001
    tolerance_below: 0.001
    weight: 1.0
