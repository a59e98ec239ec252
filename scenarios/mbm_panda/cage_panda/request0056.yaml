max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.777515752720033
      - position: -0.2236247314125747
        joint_name: panda_joint2
      - position: 2.8973
        joint_name: panda_joint3
      - position: -1.810576279435415
        joint_name: panda_joint4
      - position: 2.89404386858368
        joint_name: panda_joint5
      - position: 2.655515122391013
        joint_name: panda_joint6
      - position: -2.086293290789874
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0
group_name: panda_arm
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
allowed_planning_time: 60
num_planning_attempts: 2
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]