num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -1.853741531372715
        joint_name: panda_joint1
      - position: -1.566206344341958
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 1.633519329916527
      - position: -2.178419718281878
        joint_name: panda_joint4
      - position: -2.8973
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.898521114650332
      - position: 2.141358145038658
        joint_name: panda_joint7
group_name: panda_arm
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
planner_id: BKPIECEGood