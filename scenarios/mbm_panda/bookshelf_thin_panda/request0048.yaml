max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.6584881151417223
      - joint_name: panda_joint2
        position: 1.7628
      - position: 0.2335402440099858
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.030474876893253
      - position: -2.61032911846207
        joint_name: panda_joint5
      - position: 1.744154322161076
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.4173235908010934
allowed_planning_time: 60
group_name: panda_arm
max_velocity_scaling_factor: 0