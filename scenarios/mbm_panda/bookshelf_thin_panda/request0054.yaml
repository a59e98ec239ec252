group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: -1.265896668042114
        joint_name: panda_joint1
      - position: -1.701155570597238
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 2.019209790535474
      - joint_name: panda_joint4
        position: -1.390429854513934
      - joint_name: panda_joint5
        position: -2.875541419914192
      - joint_name: panda_joint6
        position: 1.978828982833708
      - joint_name: panda_joint7
        position: 1.844014090102974
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
allowed_planning_time: 60