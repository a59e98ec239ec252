start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -2.8973
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -0.5326171293608671
      - position: 2.896859155234005
        joint_name: panda_joint3
      - position: -1.577582658741458
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.886154741028415
      - joint_name: panda_joint6
        position: 2.591218859574329
      - position: -2.014769362365064
        joint_name: panda_joint7
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
group_name: panda_arm