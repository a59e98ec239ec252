max_velocity_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.636049531472223
      - position: 1.401600138917589
        joint_name: panda_joint2
      - position: -1.472402426444406
        joint_name: panda_joint3
      - position: -2.006461592638426
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.8973
      - position: 2.717200230536316
        joint_name: panda_joint6
      - position: 1.975640163085785
        joint_name: panda_joint7
group_name: panda_arm
planner_id: BKPIECEGood