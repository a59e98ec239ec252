max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.861317298961135
      - joint_name: panda_joint2
        position: -0.2827026078386727
      - joint_name: panda_joint3
        position: 2.706162343235824
      - position: -1.850907847841967
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.892738500509869
      - position: 2.572129643974993
        joint_name: panda_joint6
      - position: -2.025538376878492
        joint_name: panda_joint7
group_name: panda_arm
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""