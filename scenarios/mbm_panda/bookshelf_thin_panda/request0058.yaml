start_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -2.895669481901293
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -0.602367753754033
      - joint_name: panda_joint3
        position: -2.34660667379647
      - joint_name: panda_joint4
        position: -1.932646086444546
      - position: -2.733911415987715
        joint_name: panda_joint5
      - position: 2.132030475537643
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.1121108975565315
max_velocity_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
group_name: panda_arm