max_velocity_scaling_factor: 0
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: 0.6763771314319917
        joint_name: panda_joint1
      - position: 0.3522532678543891
        joint_name: panda_joint2
      - position: -1.036785893838116
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.950486701035857
      - joint_name: panda_joint5
        position: 2.896180783512937
      - joint_name: panda_joint6
        position: 2.518525320850738
      - joint_name: panda_joint7
        position: -1.840958466404456
planner_id: BKPIECEGood
group_name: panda_arm
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]