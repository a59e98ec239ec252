num_planning_attempts: 2
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - position: 1.948456482474983
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -0.9167086583104945
      - joint_name: panda_joint3
        position: -1.570926868130608
      - joint_name: panda_joint4
        position: -1.909737659860354
      - position: 0.1122631615264953
        joint_name: panda_joint5
      - position: 3.549411917522477
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 2.8973
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
group_name: panda_arm
allowed_planning_time: 60