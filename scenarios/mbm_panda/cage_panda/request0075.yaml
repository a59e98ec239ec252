max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    joint_names: [virtual_joint]
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.264390965461529
        joint_name: panda_joint1
      - position: 0.6046530937695558
        joint_name: panda_joint2
      - position: -0.3667146043518052
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.527727086519969
      - position: 2.89725310988369
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.569239498163579
      - joint_name: panda_joint7
        position: -1.951030539255897
planner_id: BKPIECEGood
group_name: panda_arm
allowed_planning_time: 60
num_planning_attempts: 2