num_planning_attempts: 2
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
allowed_planning_time: 60
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.6420497781309384
      - position: 0.3507931086293757
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.4459661015622814
      - position: -1.880332838180678
        joint_name: panda_joint4
      - position: -2.8973
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.519726686812734
      - position: -2.415601876137823
        joint_name: panda_joint7
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
group_name: panda_arm
max_acceleration_scaling_factor: 0