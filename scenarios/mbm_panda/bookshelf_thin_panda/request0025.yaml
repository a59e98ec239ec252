allowed_planning_time: 60
group_name: panda_arm
max_velocity_scaling_factor: 0
workspace_parameters:
  min_corner: [-1, -1, -1]
  max_corner: [1, 1, 1]
  header:
    frame_id: ""
goal_constraints:
  - joint_constraints:
      - position: -2.629612937017662
        joint_name: panda_joint1
      - position: -1.012481114215221
        joint_name: panda_joint2
      - joint_name: panda_joint3
        position: 2.897237488018179
      - position: -1.742757048754972
        joint_name: panda_joint4
      - joint_name: panda_joint5
        position: 2.673182389905283
      - joint_name: panda_joint6
        position: 1.83676416619085
      - position: 1.153343999597425
        joint_name: panda_joint7
num_planning_attempts: 2
max_acceleration_scaling_factor: 0
start_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    twist: []
planner_id: BKPIECEGood