start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
allowed_planning_time: 60
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.703190830273134
      - position: 0.4727105203625933
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 1.188724467721224
      - position: -2.331835590268224
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.809913085607315
      - joint_name: panda_joint6
        position: 2.033752699719844
      - joint_name: panda_joint7
        position: 0.1871652461861723
group_name: panda_arm
planner_id: BKPIECEGood