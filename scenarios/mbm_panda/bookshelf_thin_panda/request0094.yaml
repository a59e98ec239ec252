goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.5053393346097144
      - joint_name: panda_joint2
        position: -0.5338969793261307
      - position: -1.139764525551953
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -2.011030549073568
      - position: 2.8973
        joint_name: panda_joint5
      - position: 2.96775676523826
        joint_name: panda_joint6
      - position: 0.5486818737310851
        joint_name: panda_joint7
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
num_planning_attempts: 2
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
group_name: panda_arm
planner_id: BKPIECEGood