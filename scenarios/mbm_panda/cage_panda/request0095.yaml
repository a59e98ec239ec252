max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.395614137712573
      - joint_name: panda_joint2
        position: -0.4450946702872329
      - position: 2.474205792065163
        joint_name: panda_joint3
      - position: -1.738422774527115
        joint_name: panda_joint4
      - position: -2.897295366879687
        joint_name: panda_joint5
      - position: 2.631524652162529
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -2.308368631862892
group_name: panda_arm
max_velocity_scaling_factor: 0
num_planning_attempts: 2
allowed_planning_time: 60
planner_id: BKPIECEGood
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
    wrench: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
workspace_parameters:
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
  header:
    frame_id: ""