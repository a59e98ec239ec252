max_acceleration_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: 0.8453454293280955
        joint_name: panda_joint1
      - position: 0.9895938691237369
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.5929975042725719
      - position: -2.184926156885181
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.896404376953338
      - joint_name: panda_joint6
        position: 1.493787606855475
      - joint_name: panda_joint7
        position: 1.280327114267673
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
group_name: panda_arm
max_velocity_scaling_factor: 0