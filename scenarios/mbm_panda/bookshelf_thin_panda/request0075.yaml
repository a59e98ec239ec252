allowed_planning_time: 60
group_name: panda_arm
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: 0.413248625547206
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.020370691576281
      - position: -1.86549804889639
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -2.097693093530294
      - position: 2.543048503055695
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 1.939212794066433
      - position: 2.314373769815358
        joint_name: panda_joint7
start_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]