group_name: panda_arm
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -2.771031143622904
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.436502273181585
      - position: 1.246353647836188
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.911446584338372
      - position: 2.8973
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 1.617309831508073
      - position: 2.618959584976602
        joint_name: panda_joint7