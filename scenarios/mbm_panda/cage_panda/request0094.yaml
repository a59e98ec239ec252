workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: 0.5641942345229278
        joint_name: panda_joint1
      - position: 0.481604559609976
        joint_name: panda_joint2
      - position: -0.5213250920425625
        joint_name: panda_joint3
      - position: -1.651354149790207
        joint_name: panda_joint4
      - position: -2.8973
        joint_name: panda_joint5
      - position: 2.650544506497137
        joint_name: panda_joint6
      - position: -2.34642396934807
        joint_name: panda_joint7
group_name: panda_arm
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
allowed_planning_time: 60
max_velocity_scaling_factor: 0