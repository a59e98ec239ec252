num_planning_attempts: 2
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 2.697606057077727
      - position: -1.175818782271838
        joint_name: panda_joint2
      - position: -2.358781108309024
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.956938719673939
      - joint_name: panda_joint5
        position: 2.190313088299227
      - position: 2.250077652380532
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.4911889658575865
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
group_name: panda_arm
max_velocity_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]