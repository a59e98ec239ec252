allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
max_velocity_scaling_factor: 0
max_acceleration_scaling_factor: 0
num_planning_attempts: 2
planner_id: BKPIECEGood
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: 0.03883013059398802
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 0.6010941317570562
      - position: -0.1150697180774601
        joint_name: panda_joint3
      - position: -1.611868033528164
        joint_name: panda_joint4
      - position: 2.8973
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.481851488956057
      - position: -2.090459962000451
        joint_name: panda_joint7