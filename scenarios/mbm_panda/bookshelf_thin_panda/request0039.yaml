workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
group_name: panda_arm
max_velocity_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -2.559725932887919
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.135490990546949
      - joint_name: panda_joint3
        position: -1.822091523389737
      - joint_name: panda_joint4
        position: -2.003653378565651
      - position: -2.8973
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 1.753385918409034
      - position: -0.3769312897275069
        joint_name: panda_joint7
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []