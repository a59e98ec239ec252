planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.1336249333560819
      - position: 1.14673830358882
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 0.3531027456022013
      - position: -1.44490841651368
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.320922879943422
      - position: 2.204909918426442
        joint_name: panda_joint6
      - position: 0.9568849583093554
        joint_name: panda_joint7
max_velocity_scaling_factor: 0
group_name: panda_arm
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
allowed_planning_time: 60
num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_acceleration_scaling_factor: 0