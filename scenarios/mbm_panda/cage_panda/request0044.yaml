allowed_planning_time: 60
max_acceleration_scaling_factor: 0
group_name: panda_arm
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -0.2817848943212234
        joint_name: panda_joint1
      - position: 0.7688783579359485
        joint_name: panda_joint2
      - position: 0.4520085889280059
        joint_name: panda_joint3
      - position: -1.378374072934581
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.8973
      - position: 2.637641386122848
        joint_name: panda_joint6
      - position: -2.453663728018471
        joint_name: panda_joint7
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
max_velocity_scaling_factor: 0
num_planning_attempts: 2