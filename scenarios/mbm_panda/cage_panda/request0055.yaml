workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
goal_constraints:
  - joint_constraints:
      - position: 0.4582883877396861
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.3865949565785897
      - position: -0.8879809247683595
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.868949300619617
      - position: 2.890159344494694
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.543437564805122
      - position: -1.838919614185553
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
group_name: panda_arm
planner_id: BKPIECEGood
num_planning_attempts: 2
max_velocity_scaling_factor: 0