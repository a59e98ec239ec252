allowed_planning_time: 60
workspace_parameters:
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -0.6512855593469705
      - joint_name: panda_joint2
        position: 0.4219719575862046
      - joint_name: panda_joint3
        position: 0.4937318260898259
      - joint_name: panda_joint4
        position: -2.045966665283572
      - position: 2.833377033666009
        joint_name: panda_joint5
      - joint_name: panda_joint6
        position: 2.307665061907854
      - joint_name: panda_joint7
        position: -2.34263949958089
planner_id: BKPIECEGood
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
max_velocity_scaling_factor: 0
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
group_name: panda_arm