max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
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
num_planning_attempts: 2
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.079677576030146
      - position: -0.9304333889755952
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 2.8973
      - position: -1.920979836258385
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.702768552495788
      - joint_name: panda_joint6
        position: 1.763151589019765
      - joint_name: panda_joint7
        position: 1.090741973655628
max_velocity_scaling_factor: 0