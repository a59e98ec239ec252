planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
max_velocity_scaling_factor: 0
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -0.9310608903969618
        joint_name: panda_joint1
      - position: 1.762057599261412
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 1.99620048679725
      - joint_name: panda_joint4
        position: -1.916520729486042
      - joint_name: panda_joint5
        position: -2.470796616741211
      - position: 2.504113725353458
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -1.607058777927527
num_planning_attempts: 2
group_name: panda_arm