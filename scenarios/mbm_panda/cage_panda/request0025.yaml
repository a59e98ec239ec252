max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
group_name: panda_arm
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: 0.03153557708156592
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.4090306408611229
      - position: -0.4696709079881776
        joint_name: panda_joint3
      - position: -1.893935012188142
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.8973
      - position: 2.411854546142075
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -1.99211687336688
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""