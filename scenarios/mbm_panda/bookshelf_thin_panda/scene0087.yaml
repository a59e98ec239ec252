robot_model_name: panda
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    twist: []
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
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
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [-0.2050952307154578, 1.113190934955205, -0.26]
          orientation: [0, 0, 0.6867803508361553, 0.7268650147760363]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.6867803508361553, 0.7268650147760363]
          position: [0.02755912474107661, 0.7995034328196691, 0.74]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can10
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.6867803508361553, 0.7268650147760363]
          position: [-0.2125547231065983, 0.8131315012350183, -0.26]
      id: Can2
    - primitive_poses:
        - orientation: [0, 0, 0.6867803508361553, 0.7268650147760363]
          position: [0.3289531864737151, 1.08288011185274, -0.01000000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can3
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can4
      primitive_poses:
        - orientation: [0, 0, 0.6867803508361553, 0.7268650147760363]
          position: [0.2593939364743557, 0.7863452551315375, -0.01000000000000001]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.6867803508361553, 0.7268650147760363]
          position: [0.02495870048868315, 1.100133834160007, 0.24]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.004697784342287209, 0.801334228368515, 0.24]
          orientation: [0, 0, 0.6867803508361553, 0.7268650147760363]
    - primitive_poses:
        - position: [0.2182659124404301, 1.089162355699797, 0.49]
          orientation: [0, 0, 0.6867803508361553, 0.7268650147760363]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can7
    - primitive_poses:
        - position: [0.2383567724517717, 0.7875392550325619, 0.49]
          orientation: [0, 0, 0.6867803508361553, 0.7268650147760363]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can9
      primitive_poses:
        - position: [-0.1675416589984369, 1.111059518341013, 0.74]
          orientation: [0, 0, 0.6867803508361553, 0.7268650147760363]
    - primitive_poses:
        - orientation: [0, 0, 0.6867803508361553, 0.7268650147760363]
          position: [0.6311980986273897, 1.266047562809916, 0.12]
      id: leg_bl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitive_poses:
        - position: [-0.3671951210894371, 1.322713062220651, 0.12]
          orientation: [0, 0, 0.6867803508361553, 0.7268650147760363]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_br
    - primitive_poses:
        - orientation: [0, 0, 0.6867803508361553, 0.7268650147760363]
          position: [0.5971987989809489, 0.6670116309798201, 0.12]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_fl
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_fr
      primitive_poses:
        - position: [-0.401194420735878, 0.723677130390555, 0.12]
          orientation: [0, 0, 0.6867803508361553, 0.7268650147760363]
    - id: shelf_bottom
      primitive_poses:
        - orientation: [0, 0, 0.6867803508361553, 0.7268650147760363]
          position: [0.1150018389457559, 0.9948623466002356, -0.35]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_middle
      primitive_poses:
        - orientation: [0, 0, 0.6867803508361553, 0.7268650147760363]
          position: [0.1150018389457559, 0.9948623466002356, 0.15]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.1150018389457559, 0.9948623466002356, -0.09999999999999998]
          orientation: [0, 0, 0.6867803508361553, 0.7268650147760363]
      id: shelf_middle_bottom
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.6867803508361553, 0.7268650147760363]
          position: [0.1150018389457559, 0.9948623466002356, 0.4000000000000001]
      id: shelf_middle_top
    - primitive_poses:
        - position: [0.1150018389457559, 0.9948623466002356, 0.6500000000000001]
          orientation: [0, 0, 0.6867803508361553, 0.7268650147760363]
      id: shelf_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [0.1150018389457559, 0.9948623466002356, 0.9000000000000001]
          orientation: [0, 0, 0.6867803508361553, 0.7268650147760363]
      id: shelf_top_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      id: shelf_vert
      primitive_poses:
        - orientation: [0, 0, 0.6867803508361553, 0.7268650147760363]
          position: [0.1150018389457559, 0.9948623466002356, 0.2000000000000001]