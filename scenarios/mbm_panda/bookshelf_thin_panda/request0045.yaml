start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
goal_constraints:
  - joint_constraints:
      - position: 2.8973
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.660471518033829
      - position: -1.187287050770903
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -2.122658252574681
      - position: -2.532182736414334
        joint_name: panda_joint5
      - position: 2.456179716071007
        joint_name: panda_joint6
      - position: -1.392777483795215
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
allowed_planning_time: 60
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
group_name: panda_arm
num_planning_attempts: 2