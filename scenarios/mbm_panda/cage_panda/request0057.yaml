goal_constraints:
  - joint_constraints:
      - position: -2.761207592383335
        joint_name: panda_joint1
      - position: -0.7987441455223806
        joint_name: panda_joint2
      - position: 2.807515123169742
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.373818761526924
      - joint_name: panda_joint5
        position: -2.89729744886777
      - joint_name: panda_joint6
        position: 2.582288162942009
      - joint_name: panda_joint7
        position: -2.32825429669922
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
group_name: panda_arm
planner_id: BKPIECEGood