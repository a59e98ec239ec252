group_name: panda_arm
planner_id: BKPIECEGood
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.469666879628975
      - joint_name: panda_joint2
        position: -0.6246371596084398
      - joint_name: panda_joint3
        position: 2.728352079513293
      - position: -1.591091180998727
        joint_name: panda_joint4
      - position: 2.8973
        joint_name: panda_joint5
      - position: 2.486542956933453
        joint_name: panda_joint6
      - position: -1.919981731648932
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0