goal_constraints:
  - joint_constraints:
      - position: -2.56406021644745
        joint_name: panda_joint1
      - position: -1.7628
        joint_name: panda_joint2
      - position: 2.598982985277613
        joint_name: panda_joint3
      - position: -1.323118195214631
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -1.984671559203658
      - joint_name: panda_joint6
        position: 2.068015244285964
      - position: 0.9813326088056303
        joint_name: panda_joint7
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
group_name: panda_arm
num_planning_attempts: 2
planner_id: BKPIECEGood
allowed_planning_time: 60
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""