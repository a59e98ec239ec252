workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.8973
      - position: -0.3856755728990907
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 2.825682151405358
      - position: -1.787430933294479
        joint_name: panda_joint4
      - position: 2.87968775028922
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.526887550237267
      - joint_name: panda_joint7
        position: -2.017277012444717
max_velocity_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60
group_name: panda_arm
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
planner_id: BKPIECEGood