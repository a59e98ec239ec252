planner_id: BKPIECEGood
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
workspace_parameters:
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
num_planning_attempts: 2
group_name: panda_arm
allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.3695695054318356
      - joint_name: panda_joint2
        position: 0.7807111620789781
      - joint_name: panda_joint3
        position: 0.1904728694320772
      - joint_name: panda_joint4
        position: -1.245290469869929
      - joint_name: panda_joint5
        position: 2.8973
      - position: 2.710355771439381
        joint_name: panda_joint6
      - position: -2.266338345348155
        joint_name: panda_joint7
max_acceleration_scaling_factor: 0