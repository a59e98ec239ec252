group_name: panda_arm
planner_id: BKPIECEGood
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - position: -1.202342480021294
        joint_name: panda_joint1
      - position: 1.015133403594104
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 1.765615236787493
      - joint_name: panda_joint4
        position: -1.928970844906406
      - joint_name: panda_joint5
        position: -2.598609268195008
      - joint_name: panda_joint6
        position: 2.712354977483788
      - joint_name: panda_joint7
        position: -0.7236436707343112
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
allowed_planning_time: 60
start_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0