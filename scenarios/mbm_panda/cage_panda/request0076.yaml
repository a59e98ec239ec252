group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.3921788235613827
      - position: 0.47682052349732
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.4765956125748714
      - joint_name: panda_joint4
        position: -1.892470195099518
      - joint_name: panda_joint5
        position: -2.8973
      - joint_name: panda_joint6
        position: 2.407991103944382
      - joint_name: panda_joint7
        position: -2.31642042045372
planner_id: BKPIECEGood
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_velocity_scaling_factor: 0
num_planning_attempts: 2