workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -1.819240562058914
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -0.1812293534450387
      - joint_name: panda_joint3
        position: -2.8973
      - position: -2.312137534111024
        joint_name: panda_joint4
      - position: -2.60016532436687
        joint_name: panda_joint5
      - position: 2.143043813762183
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.4323003320842976
group_name: panda_arm
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood
num_planning_attempts: 2
max_acceleration_scaling_factor: 0