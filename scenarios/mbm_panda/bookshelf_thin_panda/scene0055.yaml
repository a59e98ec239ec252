world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.6175997368436819, -0.7842335584194094, -0.26]
          orientation: [0, 0, -0.4686482723208012, 0.8833848520609396]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can10
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.4305922188901881, -0.5485579908976919, 0.74]
          orientation: [0, 0, -0.4686482723208012, 0.8833848520609396]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
      primitive_poses:
        - position: [0.7173937067587909, -0.3543289749778802, -0.26]
          orientation: [0, 0, -0.4686482723208012, 0.8833848520609396]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
      primitive_poses:
        - orientation: [0, 0, -0.4686482723208012, 0.8833848520609396]
          position: [0.3725973131135469, -0.9501552208651581, -0.01000000000000001]
    - id: Can4
      primitive_poses:
        - orientation: [0, 0, -0.4686482723208012, 0.8833848520609396]
          position: [0.0972096058385471, -0.7743328895532449, -0.01000000000000001]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8274866776788459, -0.6420929639762226, 0.24]
          orientation: [0, 0, -0.4686482723208012, 0.8833848520609396]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6534128574534446, -0.3976583784989126, 0.24]
          orientation: [0, 0, -0.4686482723208012, 0.8833848520609396]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2520067849639578, -1.031822090119602, 0.49]
          orientation: [0, 0, -0.4686482723208012, 0.8833848520609396]
    - id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, -0.4686482723208012, 0.8833848520609396]
          position: [0.05065958888113806, -0.8058577050340849, 0.49]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7846181774220576, -0.6711245658717081, 0.74]
          orientation: [0, 0, -0.4686482723208012, 0.8833848520609396]
    - primitive_poses:
        - orientation: [0, 0, -0.4686482723208012, 0.8833848520609396]
          position: [0.2534953695284424, -1.272361753744636, 0.12]
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - position: [1.081488938953894, -0.7116241600431797, 0.12]
          orientation: [0, 0, -0.4686482723208012, 0.8833848520609396]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, -0.4686482723208012, 0.8833848520609396]
          position: [-0.08294718669243131, -0.7755656120893649, 0.12]
    - primitive_poses:
        - position: [0.7450463827330205, -0.2148280183879087, 0.12]
          orientation: [0, 0, -0.4686482723208012, 0.8833848520609396]
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - orientation: [0, 0, -0.4686482723208012, 0.8833848520609396]
          position: [0.4992708761307315, -0.7435948860662724, -0.35]
      id: shelf_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_middle
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.4992708761307315, -0.7435948860662724, 0.15]
          orientation: [0, 0, -0.4686482723208012, 0.8833848520609396]
    - primitive_poses:
        - position: [0.4992708761307315, -0.7435948860662724, -0.09999999999999998]
          orientation: [0, 0, -0.4686482723208012, 0.8833848520609396]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.4992708761307315, -0.7435948860662724, 0.4000000000000001]
          orientation: [0, 0, -0.4686482723208012, 0.8833848520609396]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, -0.4686482723208012, 0.8833848520609396]
          position: [0.4992708761307315, -0.7435948860662724, 0.6500000000000001]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, -0.4686482723208012, 0.8833848520609396]
          position: [0.4992708761307315, -0.7435948860662724, 0.9000000000000001]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - orientation: [0, 0, -0.4686482723208012, 0.8833848520609396]
          position: [0.4992708761307315, -0.7435948860662724, 0.2000000000000001]
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
robot_model_name: panda
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
name: ""
allowed_collision_matrix:
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]
  entry_values:
    - [false, true, false, false, false, true, true, false, true, true, true]
    - [true, false, false, false, false, true, true, false, true, true, true]
    - [false, false, false, true, true, true, true, false, false, false, false]
    - [false, false, true, false, true, true, true, false, false, false, false]
    - [false, false, true, true, false, true, true, false, true, false, false]
    - [true, true, true, true, true, false, true, true, true, true, true]
    - [true, true, true, true, true, true, false, true, true, true, true]
    - [false, false, false, false, false, true, true, false, true, false, false]
    - [true, true, false, false, true, true, true, true, false, true, true]
    - [true, true, false, false, false, true, true, false, true, false, true]
    - [true, true, false, false, false, true, true, false, true, true, false]