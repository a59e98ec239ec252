num_planning_attempts: 2
group_name: panda_arm
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
goal_constraints:
  - joint_constraints:
      - position: 0.4346139466065964
        joint_name: panda_joint1
      - position: 0.3912898447680507
        joint_name: panda_joint2
      - position: -0.183952584386569
        joint_name: panda_joint3
      - position: -1.97114686259743
        joint_name: panda_joint4
      - position: -2.8973
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.361764694087099
      - joint_name: panda_joint7
        position: -2.466315580408736
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
allowed_planning_time: 60
planner_id: BKPIECEGood