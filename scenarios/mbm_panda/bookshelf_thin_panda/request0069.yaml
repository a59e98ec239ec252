max_velocity_scaling_factor: 0
group_name: panda_arm
allowed_planning_time: 60
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -1.33062826925948
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.7429860914489949
      - joint_name: panda_joint3
        position: 1.638909045757977
      - position: -1.681830516238121
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.8973
      - joint_name: panda_joint6
        position: 3.090637521968292
      - position: 0.2896498291350729
        joint_name: panda_joint7
num_planning_attempts: 2