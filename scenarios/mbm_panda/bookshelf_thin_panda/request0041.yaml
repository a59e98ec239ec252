start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
    wrench: []
    joint_names: [virtual_joint]
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -0.3809647932305559
        joint_name: panda_joint1
      - position: 1.076436178801767
        joint_name: panda_joint2
      - position: -0.3676574937102897
        joint_name: panda_joint3
      - position: -1.633898522869393
        joint_name: panda_joint4
      - position: 2.8973
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 1.94567663151786
      - joint_name: panda_joint7
        position: 1.198521365820041
group_name: panda_arm
allowed_planning_time: 60
max_acceleration_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
num_planning_attempts: 2
planner_id: BKPIECEGood