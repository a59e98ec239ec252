max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
num_planning_attempts: 2
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
goal_constraints:
  - joint_constraints:
      - position: -0.09984312976843673
        joint_name: panda_joint1
      - position: 0.4957285266748989
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.06094946205914852
      - position: -1.735358224470336
        joint_name: panda_joint4
      - position: 2.8973
        joint_name: panda_joint5
      - position: 2.47578223226288
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -2.189864399225346
group_name: panda_arm