group_name: panda_arm
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
num_planning_attempts: 2
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.551847911745677
      - joint_name: panda_joint2
        position: -0.5006964098780531
      - position: 2.207509695250543
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -2.057641528774038
      - position: 2.8973
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.250538085385299
      - position: -1.801486571807962
        joint_name: panda_joint7