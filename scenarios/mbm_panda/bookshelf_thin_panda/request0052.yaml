planner_id: BKPIECEGood
num_planning_attempts: 2
group_name: panda_arm
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.755340316773781
      - joint_name: panda_joint2
        position: 1.471747097598704
      - position: -1.496031444403762
        joint_name: panda_joint3
      - position: -1.927940131284994
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.863854988031421
      - position: 2.829953598014312
        joint_name: panda_joint6
      - position: 1.989205966499702
        joint_name: panda_joint7
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]