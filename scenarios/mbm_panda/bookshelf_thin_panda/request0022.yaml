num_planning_attempts: 2
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -1.793382924945314
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.629177230386333
      - joint_name: panda_joint3
        position: 1.161385746209266
      - position: -2.072623050653287
        joint_name: panda_joint4
      - position: 2.8973
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 1.795879379925089
      - joint_name: panda_joint7
        position: 2.74946729620056
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
group_name: panda_arm
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]