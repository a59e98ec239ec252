workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
group_name: panda_arm
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.389427195839525
      - joint_name: panda_joint2
        position: 0.3661393775266344
      - joint_name: panda_joint3
        position: -0.5946491738400534
      - position: -2.098008847767133
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.43097956558653
      - joint_name: panda_joint6
        position: 2.293668495093208
      - joint_name: panda_joint7
        position: 0.5055129177373032
max_velocity_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60
planner_id: BKPIECEGood