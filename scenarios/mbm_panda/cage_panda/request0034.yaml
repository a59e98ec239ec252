planner_id: BKPIECEGood
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - position: 0.4942455295488526
        joint_name: panda_joint1
      - position: 0.6260141591776206
        joint_name: panda_joint2
      - position: -0.5391819372386922
        joint_name: panda_joint3
      - position: -1.484555777166805
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: -2.8973
      - position: 2.695586610138577
        joint_name: panda_joint6
      - position: -2.260780003792501
        joint_name: panda_joint7
start_state:
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
max_velocity_scaling_factor: 0
group_name: panda_arm
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
num_planning_attempts: 2