max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
planner_id: BKPIECEGood
allowed_planning_time: 60
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.03470968325268635
      - joint_name: panda_joint2
        position: -1.137812681897007
      - joint_name: panda_joint3
        position: -1.383005835494471
      - joint_name: panda_joint4
        position: -1.906865404340503
      - joint_name: panda_joint5
        position: -2.55134118635135
      - position: 2.980027302990112
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -0.9143632940081585
num_planning_attempts: 2
max_velocity_scaling_factor: 0