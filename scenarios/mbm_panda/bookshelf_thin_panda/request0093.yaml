group_name: panda_arm
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 1.303824455473922
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.748284556840715
      - position: 0.4860414329877817
        joint_name: panda_joint3
      - position: -1.30778149052755
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.890297978703872
      - position: 1.758738100535812
        joint_name: panda_joint6
      - position: 0.3319112847629956
        joint_name: panda_joint7
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
num_planning_attempts: 2
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    twist: []
allowed_planning_time: 60