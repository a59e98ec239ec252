num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.698755235358445
      - joint_name: panda_joint2
        position: 1.047522079912893
      - position: 0.07546647694849133
        joint_name: panda_joint3
      - position: -1.584433980750335
        joint_name: panda_joint4
      - position: 2.476022362447439
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.017227638791056
      - joint_name: panda_joint7
        position: 1.030321381316767
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
allowed_planning_time: 60
group_name: panda_arm