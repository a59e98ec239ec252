workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.442823558547703
      - position: -0.6615052773948026
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 2.508495652261312
      - position: -1.692986232264433
        joint_name: panda_joint4
      - position: -2.578218086341997
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.515704692109273
      - position: 0.7118739401177113
        joint_name: panda_joint7
planner_id: BKPIECEGood
num_planning_attempts: 2
group_name: panda_arm
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0