planner_id: BKPIECEGood
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.8973
      - position: -0.8015398156544228
        joint_name: panda_joint2
      - position: 1.961957266785752
        joint_name: panda_joint3
      - position: -1.964500560265564
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.539801703234092
      - joint_name: panda_joint6
        position: 2.5665978347834
      - joint_name: panda_joint7
        position: 1.026897996519725
allowed_planning_time: 60
num_planning_attempts: 2
max_velocity_scaling_factor: 0
group_name: panda_arm
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []