goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.113601086487523
      - position: -0.9335857924132285
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 2.822262706429769
      - position: -1.936417599070324
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.724896330812802
      - joint_name: panda_joint6
        position: 1.741120677116088
      - position: 1.130960247479724
        joint_name: panda_joint7
num_planning_attempts: 2
group_name: panda_arm
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
allowed_planning_time: 60
max_velocity_scaling_factor: 0