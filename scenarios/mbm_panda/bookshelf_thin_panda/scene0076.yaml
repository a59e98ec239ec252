name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: panda
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.4555071560613445, 0.8902321218518831]
          position: [0.491832317179874, 0.8414594947666293, -0.26]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.4555071560613445, 0.8902321218518831]
          position: [0.2556503892361916, 0.6419225179906691, 0.74]
      id: Can10
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.4555071560613445, 0.8902321218518831]
          position: [0.1604983599141183, 0.7105605945388689, -0.26]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
      primitive_poses:
        - position: [0.7151878031325084, 0.6803416389362978, -0.01000000000000001]
          orientation: [0, 0, 0.4555071560613445, 0.8902321218518831]
    - primitive_poses:
        - orientation: [0, 0, 0.4555071560613445, 0.8902321218518831]
          position: [0.5190699279058589, 0.4519043902815864, -0.01000000000000001]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4555071560613445, 0.8902321218518831]
          position: [0.2951737160447328, 0.9833195077873331, 0.24]
    - id: Can6
      primitive_poses:
        - orientation: [0, 0, 0.4555071560613445, 0.8902321218518831]
          position: [0.2379314788428003, 0.6547040838342696, 0.24]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.4555071560613445, 0.8902321218518831]
          position: [0.7312948485081281, 0.6687227946369819, 0.49]
    - primitive_poses:
        - orientation: [0, 0, 0.4555071560613445, 0.8902321218518831]
          position: [0.7525614992672075, 0.283474852176697, 0.49]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4555071560613445, 0.8902321218518831]
          position: [0.3969202772299673, 0.9099244545771737, 0.74]
    - primitive_poses:
        - orientation: [0, 0, 0.4555071560613445, 0.8902321218518831]
          position: [1.14595938393012, 0.6162086393071392, 0.12]
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - orientation: [0, 0, 0.4555071560613445, 0.8902321218518831]
          position: [0.3349451798117049, 1.201235100860951, 0.12]
      id: leg_br
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitive_poses:
        - position: [0.7949435069978328, 0.1296001168360902, 0.12]
          orientation: [0, 0, 0.4555071560613445, 0.8902321218518831]
      id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - position: [-0.01607069712058223, 0.7146265783899021, 0.12]
          orientation: [0, 0, 0.4555071560613445, 0.8902321218518831]
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: shelf_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.564944343404769, 0.6654176088485206, -0.35]
          orientation: [0, 0, 0.4555071560613445, 0.8902321218518831]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.564944343404769, 0.6654176088485206, 0.15]
          orientation: [0, 0, 0.4555071560613445, 0.8902321218518831]
    - primitive_poses:
        - position: [0.564944343404769, 0.6654176088485206, -0.09999999999999998]
          orientation: [0, 0, 0.4555071560613445, 0.8902321218518831]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.564944343404769, 0.6654176088485206, 0.4000000000000001]
          orientation: [0, 0, 0.4555071560613445, 0.8902321218518831]
      id: shelf_middle_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.564944343404769, 0.6654176088485206, 0.6500000000000001]
          orientation: [0, 0, 0.4555071560613445, 0.8902321218518831]
    - primitive_poses:
        - orientation: [0, 0, 0.4555071560613445, 0.8902321218518831]
          position: [0.564944343404769, 0.6654176088485206, 0.9000000000000001]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.564944343404769, 0.6654176088485206, 0.2000000000000001]
          orientation: [0, 0, 0.4555071560613445, 0.8902321218518831]
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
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