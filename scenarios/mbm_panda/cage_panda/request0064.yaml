num_planning_attempts: 2
group_name: panda_arm
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
allowed_planning_time: 60
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.991147645134821
      - joint_name: panda_joint2
        position: -0.4057614430619445
      - joint_name: panda_joint3
        position: -2.593793131303824
      - joint_name: panda_joint4
        position: -2.005426063048684
      - position: 2.887363128119842
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.376820185406512
      - joint_name: panda_joint7
        position: -2.385539207804178
planner_id: BKPIECEGood