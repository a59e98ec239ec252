max_acceleration_scaling_factor: 0
planner_id: BKPIECEGood
goal_constraints:
  - joint_constraints:
      - position: -0.2400401173893378
        joint_name: panda_joint1
      - position: 1.7628
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.4128116577865446
      - joint_name: panda_joint4
        position: -1.107556530816615
      - position: -2.341460317333905
        joint_name: panda_joint5
      - position: 2.035417358245494
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: 0.8986431840819701
num_planning_attempts: 2
max_velocity_scaling_factor: 0
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
allowed_planning_time: 60
group_name: panda_arm