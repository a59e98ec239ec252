num_planning_attempts: 2
group_name: panda_arm
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - position: 1.857836645574326
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: -0.09622408566980957
      - joint_name: panda_joint3
        position: 2.897299999971229
      - joint_name: panda_joint4
        position: -1.75088652797662
      - position: 2.493654639201643
        joint_name: panda_joint5
      - position: 2.803494208034768
        joint_name: panda_joint6
      - position: 1.430489198182912
        joint_name: panda_joint7
max_velocity_scaling_factor: 0
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]