num_planning_attempts: 2
allowed_planning_time: 60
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
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
planner_id: BKPIECEGood
group_name: panda_arm
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: -2.121873747371723
        joint_name: panda_joint1
      - joint_name: panda_joint2
        position: 1.024853703731732
      - position: 0.289916984027671
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -1.695615577742827
      - position: 2.488240294691713
        joint_name: panda_joint5
      - position: 2.055104937931732
        joint_name: panda_joint6
      - position: 0.8516983446378084
        joint_name: panda_joint7
max_velocity_scaling_factor: 0