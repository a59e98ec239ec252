planner_id: BKPIECEGood
group_name: panda_arm
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.9197211984837682
        joint_name: panda_joint1
      - position: 0.3932872829813446
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.9647289933451504
      - position: -2.195038777188588
        joint_name: panda_joint4
      - position: -2.816196043836464
        joint_name: panda_joint5
      - position: 2.343191461090312
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.8884574452268519
allowed_planning_time: 60
max_velocity_scaling_factor: 0
num_planning_attempts: 2
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]