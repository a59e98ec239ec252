goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.5583294376210962
      - joint_name: panda_joint2
        position: 0.5863769893862142
      - position: -0.5844324953964807
        joint_name: panda_joint3
      - position: -1.782501601099737
        joint_name: panda_joint4
      - position: -2.868120977775956
        joint_name: panda_joint5
      - position: 2.450368490170521
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -2.263782911884447
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
allowed_planning_time: 60
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
group_name: panda_arm
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]