allowed_planning_time: 60
goal_constraints:
  - joint_constraints:
      - position: -0.369762225083162
        joint_name: panda_joint1
      - position: 0.374069381670191
        joint_name: panda_joint2
      - position: 0.2063446330503685
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.648089280497356
      - joint_name: panda_joint5
        position: 2.896638297141723
      - joint_name: panda_joint6
        position: 2.685459991194
      - position: -2.218212351578078
        joint_name: panda_joint7
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""
num_planning_attempts: 2
planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
group_name: panda_arm
start_state:
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]