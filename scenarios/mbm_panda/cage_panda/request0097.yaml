max_acceleration_scaling_factor: 0
num_planning_attempts: 2
max_velocity_scaling_factor: 0
group_name: panda_arm
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: 0.02126921717780452
        joint_name: panda_joint1
      - position: 0.2535682082010774
        joint_name: panda_joint2
      - position: -0.654838393999348
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.88505074174366
      - joint_name: panda_joint5
        position: 2.878905230292656
      - position: 2.598636605618786
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -1.977868906292964
start_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]