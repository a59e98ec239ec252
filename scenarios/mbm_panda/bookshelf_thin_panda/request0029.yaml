allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.2171464074357257
      - joint_name: panda_joint2
        position: 1.63660252018778
      - position: -1.972233881669719
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.91051228736797
      - joint_name: panda_joint5
        position: 2.8973
      - position: 1.947072909942407
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 2.78470945230317
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
max_velocity_scaling_factor: 0
num_planning_attempts: 2
planner_id: BKPIECEGood
group_name: panda_arm
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]