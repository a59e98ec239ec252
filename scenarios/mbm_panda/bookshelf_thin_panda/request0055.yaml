goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.052062402127422
      - position: 1.196029000906098
        joint_name: panda_joint2
      - position: -0.6005132955641035
        joint_name: panda_joint3
      - position: -1.633267355271737
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.873338317190818
      - joint_name: panda_joint6
        position: 1.777813192838594
      - joint_name: panda_joint7
        position: 1.409175049637076
max_velocity_scaling_factor: 0
num_planning_attempts: 2
group_name: panda_arm
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
planner_id: BKPIECEGood
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]