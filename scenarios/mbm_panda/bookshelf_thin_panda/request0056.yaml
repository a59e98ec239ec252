group_name: panda_arm
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood
allowed_planning_time: 60
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: 1.397291045342629
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.662607939329682
      - position: -1.98621715461107
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.765204857806335
      - position: 2.897299753183789
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.081685148943951
      - position: 2.858473184386696
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0