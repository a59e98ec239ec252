max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
num_planning_attempts: 2
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -1.846550989413206
        joint_name: panda_joint1
      - position: -1.597300028701928
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -2.897299668735259
      - joint_name: panda_joint4
        position: -1.482366716492693
      - position: -2.787754133193628
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 1.541916747166506
      - joint_name: panda_joint7
        position: 0.5307303838197263
planner_id: BKPIECEGood
group_name: panda_arm