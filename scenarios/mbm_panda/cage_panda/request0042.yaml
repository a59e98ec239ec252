planner_id: BKPIECEGood
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.353834050516563
      - position: 0.7957372519992053
        joint_name: panda_joint2
      - position: -1.124887323315996
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.870809922466333
      - position: -2.8973
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.542770559078813
      - position: -1.855128631078027
        joint_name: panda_joint7
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
group_name: panda_arm
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0