planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.307465176503036
      - joint_name: panda_joint2
        position: 1.7628
      - joint_name: panda_joint3
        position: 1.225129729199994
      - joint_name: panda_joint4
        position: -1.742148256403455
      - position: 1.913392700371275
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.780626126293786
      - joint_name: panda_joint7
        position: 0.2199009116225563
max_velocity_scaling_factor: 0
group_name: panda_arm
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
allowed_planning_time: 60