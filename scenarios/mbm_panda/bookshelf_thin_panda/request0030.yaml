workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.842441426939668
      - joint_name: panda_joint2
        position: -0.2339735751546202
      - position: -2.60622498060086
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -2.279855951888884
      - joint_name: panda_joint5
        position: -2.874184637659511
      - joint_name: panda_joint6
        position: 2.185283003572644
      - position: 0.504352393386346
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
num_planning_attempts: 2