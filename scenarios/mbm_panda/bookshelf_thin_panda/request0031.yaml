group_name: panda_arm
allowed_planning_time: 60
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - position: -0.5645175193042237
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.7845202013661059
      - joint_name: panda_joint3
        position: 1.053765582497016
      - position: -1.936683832446682
        joint_name: panda_joint4
      - position: -2.897299973940079
        joint_name: panda_joint5
      - position: 2.151527636946707
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -0.02433788625976775
planner_id: BKPIECEGood