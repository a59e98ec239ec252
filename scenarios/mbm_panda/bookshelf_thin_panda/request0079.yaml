group_name: panda_arm
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 2.543550485277168
        joint_name: panda_joint1
      - position: -0.9300437846419861
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -2.663059221742749
      - position: -2.090396704731117
        joint_name: panda_joint4
      - position: 2.504270982903992
        joint_name: panda_joint5
      - position: 1.93407129015452
        joint_name: panda_joint6
      - position: 0.5789811678409948
        joint_name: panda_joint7
planner_id: BKPIECEGood
allowed_planning_time: 60