workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - position: 2.855703968689571
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -0.3577942344632383
      - joint_name: panda_joint3
        position: -2.8973
      - position: -1.950195144696777
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.895115741981889
      - position: 2.413904129007298
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -2.252019750624766
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
allowed_planning_time: 60
num_planning_attempts: 2
group_name: panda_arm
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood