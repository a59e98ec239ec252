start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -1.99839116817216
      - position: -1.7628
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 2.862626088492763
      - joint_name: panda_joint4
        position: -0.9975505976123824
      - position: -2.079943509469287
        joint_name: panda_joint5
      - position: 2.000403038571756
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.6061264370532029
allowed_planning_time: 60
group_name: panda_arm
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
planner_id: BKPIECEGood