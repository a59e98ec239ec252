start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
planner_id: BKPIECEGood
group_name: panda_arm
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: 1.516492112977575
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.455327731301301
      - position: -0.9383512234260839
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.969537554791358
      - position: -2.8973
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 1.681722299159107
      - position: 1.716072513117429
        joint_name: panda_joint7
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2