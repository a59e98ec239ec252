group_name: panda_arm
max_velocity_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
num_planning_attempts: 2
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -0.2264908091695785
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.317462430053784
      - joint_name: panda_joint3
        position: 0.02832381249981866
      - joint_name: panda_joint4
        position: -1.969839327098193
      - joint_name: panda_joint5
        position: 2.8973
      - position: 2.413109607381103
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -2.172780747339048
planner_id: BKPIECEGood