workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
max_velocity_scaling_factor: 0
allowed_planning_time: 60
group_name: panda_arm
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.08285651433713451
      - position: 0.6877245218759221
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.149987803882237
      - joint_name: panda_joint4
        position: -1.347799938781973
      - position: 2.8973
        joint_name: panda_joint5
      - position: 2.662379556181086
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -2.046963286289212
planner_id: BKPIECEGood