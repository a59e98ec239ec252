allowed_planning_time: 60
max_acceleration_scaling_factor: 0
workspace_parameters:
  header:
    frame_id: ""
  max_corner: [1, 1, 1]
  min_corner: [-1, -1, -1]
planner_id: BKPIECEGood
num_planning_attempts: 2
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
    twist: []
group_name: panda_arm
max_velocity_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: 0.8522587046358774
      - position: 0.32683823879554
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: -0.9186534672307333
      - joint_name: panda_joint4
        position: -1.873007421617287
      - joint_name: panda_joint5
        position: 2.897255896202539
      - position: 2.584791631278772
        joint_name: panda_joint6
      - position: -1.882541434005603
        joint_name: panda_joint7