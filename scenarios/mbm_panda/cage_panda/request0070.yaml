max_acceleration_scaling_factor: 0
group_name: panda_arm
goal_constraints:
  - joint_constraints:
      - position: 0.2992789568409787
        joint_name: panda_joint1
      - position: 0.5666917302663934
        joint_name: panda_joint2
      - position: -0.01988339161917503
        joint_name: panda_joint3
      - position: -1.734282632875509
        joint_name: panda_joint4
      - position: 2.8973
        joint_name: panda_joint5
      - position: 2.397527517367076
        joint_name: panda_joint6
      - joint_name: panda_joint7
        position: -2.161119711982566
max_velocity_scaling_factor: 0
allowed_planning_time: 60
start_state:
  joint_state:
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
    twist: []
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
num_planning_attempts: 2
planner_id: BKPIECEGood