max_velocity_scaling_factor: 0
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
num_planning_attempts: 2
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.607055891959306
      - joint_name: panda_joint2
        position: -1.637206334770152
      - position: 2.8973
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.344434869243305
      - joint_name: panda_joint5
        position: -2.43620919715101
      - position: 1.856431302435128
        joint_name: panda_joint6
      - position: 0.8769293848605972
        joint_name: panda_joint7
group_name: panda_arm
planner_id: BKPIECEGood