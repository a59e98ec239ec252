max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
max_acceleration_scaling_factor: 0
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: 0.8187894860395206
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -0.194048519181005
      - joint_name: panda_joint3
        position: 0.3245864765092937
      - position: -2.116392096225352
        joint_name: panda_joint4
      - position: 2.367838206607648
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.624821221019719
      - position: 1.563578265095363
        joint_name: panda_joint7
planner_id: BKPIECEGood
allowed_planning_time: 60
num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]