planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
group_name: panda_arm
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -2.1546798943877
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.4355808291955037
      - position: 1.190978939194276
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.631367912894909
      - joint_name: panda_joint5
        position: 1.899770699412257
      - joint_name: panda_joint6
        position: 2.841146620478155
      - joint_name: panda_joint7
        position: 1.600816503119594
max_acceleration_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
allowed_planning_time: 60