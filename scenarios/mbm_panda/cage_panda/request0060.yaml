group_name: panda_arm
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.02223385427842283
      - joint_name: panda_joint2
        position: 0.4825792564718778
      - position: -0.2192293706819523
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.720750791817723
      - joint_name: panda_joint5
        position: 2.8973
      - joint_name: panda_joint6
        position: 2.491224234593723
      - joint_name: panda_joint7
        position: -2.059035962321897
allowed_planning_time: 60
max_velocity_scaling_factor: 0