start_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.06607015402598551
      - position: 0.403128985378656
        joint_name: panda_joint2
      - position: -0.1497784432352176
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.861263695349653
      - position: 2.8973
        joint_name: panda_joint5
      - position: 2.429290352628696
        joint_name: panda_joint6
      - position: -2.104518483255509
        joint_name: panda_joint7
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0