allowed_planning_time: 60
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
num_planning_attempts: 2
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
goal_constraints:
  - joint_constraints:
      - position: -0.3548624775839634
        joint_name: panda_joint1
      - position: 1.7628
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.5047831261475912
      - joint_name: panda_joint4
        position: -1.217335639596754
      - position: -1.941010105887446
        joint_name: panda_joint5
      - position: 2.071523615916209
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.8443855946466446
group_name: panda_arm
max_acceleration_scaling_factor: 0