goal_constraints:
  - joint_constraints:
      - position: -0.4014425931957614
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -1.762797369371419
      - joint_name: panda_joint3
        position: 1.635182425901698
      - position: -1.556448613674238
        joint_name: panda_joint4
      - position: 1.078320462786428
        joint_name: panda_joint5
      - position: 3.210856577560436
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -1.667813724496036
max_velocity_scaling_factor: 0
num_planning_attempts: 2
group_name: panda_arm
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
allowed_planning_time: 60