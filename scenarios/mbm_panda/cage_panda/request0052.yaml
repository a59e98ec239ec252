start_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
num_planning_attempts: 2
allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - position: 0.8501698077486622
        joint_name: panda_joint1
      - position: 0.3431173146130911
        joint_name: panda_joint2
      - position: -0.6012695903410985
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.822125003523024
      - position: 2.8973
        joint_name: panda_joint5
      - position: 2.566154746917569
        joint_name: panda_joint6
      - position: -1.952638247733566
        joint_name: panda_joint7
planner_id: BKPIECEGood
group_name: panda_arm
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0