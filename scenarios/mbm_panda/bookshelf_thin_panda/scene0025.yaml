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
name: ""
robot_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: panda
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4142406308204527, 0.9101674020626499]
          position: [0.6895144438872662, 0.7034768778508768, -0.26]
      id: Can1
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.226729391085339, 0.7087305583524229, 0.74]
          orientation: [0, 0, 0.4142406308204527, 0.9101674020626499]
    - id: Can2
      primitive_poses:
        - position: [0.2674825081194526, 0.6732331845535603, -0.26]
          orientation: [0, 0, 0.4142406308204527, 0.9101674020626499]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [1.011816786863487, 0.4227403949138971, -0.01000000000000001]
          orientation: [0, 0, 0.4142406308204527, 0.9101674020626499]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6913911353808674, 0.3039941154078767, -0.01000000000000001]
          orientation: [0, 0, 0.4142406308204527, 0.9101674020626499]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4896815703497783, 0.8775382190563412, 0.24]
          orientation: [0, 0, 0.4142406308204527, 0.9101674020626499]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.2924802301912823, 0.651459304441248, 0.24]
          orientation: [0, 0, 0.4142406308204527, 0.9101674020626499]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9119165978042939, 0.5097569131999165, 0.49]
          orientation: [0, 0, 0.4142406308204527, 0.9101674020626499]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7933375616398513, 0.2151952537810692, 0.49]
          orientation: [0, 0, 0.4142406308204527, 0.9101674020626499]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5026071629113655, 0.866279581088934, 0.74]
          orientation: [0, 0, 0.4142406308204527, 0.9101674020626499]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.242579737609089, 0.4869699533693919, 0.12]
          orientation: [0, 0, 0.4142406308204527, 0.9101674020626499]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.4885231000437993, 1.143779352924339, 0.12]
          orientation: [0, 0, 0.4142406308204527, 0.9101674020626499]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.8484940978761206, 0.03453597083021828, 0.12]
          orientation: [0, 0, 0.4142406308204527, 0.9101674020626499]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.09443746031083119, 0.6913453703851652, 0.12]
          orientation: [0, 0, 0.4142406308204527, 0.9101674020626499]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6685085989599601, 0.5891576618772786, -0.35]
          orientation: [0, 0, 0.4142406308204527, 0.9101674020626499]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6685085989599601, 0.5891576618772786, 0.15]
          orientation: [0, 0, 0.4142406308204527, 0.9101674020626499]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6685085989599601, 0.5891576618772786, -0.09999999999999998]
          orientation: [0, 0, 0.4142406308204527, 0.9101674020626499]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6685085989599601, 0.5891576618772786, 0.4000000000000001]
          orientation: [0, 0, 0.4142406308204527, 0.9101674020626499]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6685085989599601, 0.5891576618772786, 0.6500000000000001]
          orientation: [0, 0, 0.4142406308204527, 0.9101674020626499]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.6685085989599601, 0.5891576618772786, 0.9000000000000001]
          orientation: [0, 0, 0.4142406308204527, 0.9101674020626499]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.6685085989599601, 0.5891576618772786, 0.2000000000000001]
          orientation: [0, 0, 0.4142406308204527, 0.9101674020626499]
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]