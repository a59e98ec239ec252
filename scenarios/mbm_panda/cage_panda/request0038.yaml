workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
group_name: panda_arm
planner_id: BKPIECEGood
allowed_planning_time: 60
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 1.276222758695919
      - position: 0.685304092689528
        joint_name: panda_joint2
      - position: -1.172616283022007
        joint_name: panda_joint3
      - position: -1.945276412394346
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.8973
      - joint_name: panda_joint6
        position: 2.541083200336249
      - position: -1.930867829779519
        joint_name: panda_joint7
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []