workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -0.2642382777792505
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.4306815805469769
      - joint_name: panda_joint3
        position: -0.2520485339674901
      - position: -1.808738479243897
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.8973
      - position: 2.456733306381974
        joint_name: panda_joint6
      - position: -2.054036646071974
        joint_name: panda_joint7
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
num_planning_attempts: 2
group_name: panda_arm
max_acceleration_scaling_factor: 0