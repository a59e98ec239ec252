group_name: panda_arm
max_velocity_scaling_factor: 0
num_planning_attempts: 2
start_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
max_acceleration_scaling_factor: 0
goal_constraints:
  - joint_constraints:
      - joint_name: panda_joint1
        position: -2.388951388545274
      - position: -0.3451631724359755
        joint_name: panda_joint2
      - position: 2.272262229843915
        joint_name: panda_joint3
      - joint_name: panda_joint4
        position: -2.031859485660381
      - joint_name: panda_joint5
        position: 2.894439788272856
      - joint_name: panda_joint6
        position: 2.393961374476967
      - joint_name: panda_joint7
        position: -1.902318900112119
allowed_planning_time: 60
workspace_parameters:
  header:
    frame_id: ""
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
planner_id: BKPIECEGood