workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
allowed_planning_time: 60
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: -0.259614133569893
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.6275064546009909
      - position: 0.130498535203601
        joint_name: panda_joint3
      - position: -1.45174501064255
        joint_name: panda_joint4
      - position: 2.8973
        joint_name: panda_joint5
      - position: 2.631157863573572
        joint_name: panda_joint6
      - position: -2.223179906448058
        joint_name: panda_joint7
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0