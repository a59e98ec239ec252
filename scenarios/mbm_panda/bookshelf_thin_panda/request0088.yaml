group_name: panda_arm
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_velocity_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: 1.239361451019424
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -0.8628152410989994
      - position: -1.62201124656172
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.563597093271369
      - joint_name: panda_joint5
        position: -2.897198775643666
      - position: 3.070286239580879
        joint_name: panda_joint6
      - position: -0.3196513115660882
        joint_name: panda_joint7