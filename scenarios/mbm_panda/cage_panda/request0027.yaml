workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_velocity_scaling_factor: 0
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: 2.287599214345045
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -0.4673049145458495
      - position: -2.585653096503879
        joint_name: panda_joint3
      - position: -1.85639857614347
        joint_name: panda_joint4
      - position: 2.8973
        joint_name: panda_joint5
      - position: 2.474541960802728
        joint_name: panda_joint6
      - position: -2.41365195195122
        joint_name: panda_joint7
planner_id: BKPIECEGood