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
robot_state:
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    twist: []
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4356086351836859, 0.9001361657846032]
          position: [0.3479313442643664, 1.011472939263604, -0.26]
      id: Can1
    - id: Can10
      primitive_poses:
        - position: [0.1238954262628347, 0.806187308993211, 0.74]
          orientation: [0, 0, 0.4356086351836859, 0.9001361657846032]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.4356086351836859, 0.9001361657846032]
          position: [0.2525490132562659, 0.7043933131652877, -0.26]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.7282038731155374, 0.7105916259635228, -0.01000000000000001]
          orientation: [0, 0, 0.4356086351836859, 0.9001361657846032]
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.4356086351836859, 0.9001361657846032]
          position: [0.4327635345105501, 0.5618029924956709, -0.01000000000000001]
    - primitive_poses:
        - orientation: [0, 0, 0.4356086351836859, 0.9001361657846032]
          position: [0.4549245605383307, 0.9268171806055571, 0.24]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.258092404353877, 0.7000072408959496, 0.24]
          orientation: [0, 0, 0.4356086351836859, 0.9001361657846032]
    - primitive_poses:
        - position: [0.8483639353750984, 0.6155179233005937, 0.49]
          orientation: [0, 0, 0.4356086351836859, 0.9001361657846032]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.4356086351836859, 0.9001361657846032]
          position: [0.5089405754824542, 0.5015297768621769, 0.49]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4086500815602074, 0.9634307273407827, 0.74]
          orientation: [0, 0, 0.4356086351836859, 0.9001361657846032]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.4356086351836859, 0.9001361657846031]
          position: [1.072255728268501, 0.6934014035234327, 0.12]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.2880415549546876, 1.313891637430246, 0.12]
          orientation: [0, 0, 0.4356086351836859, 0.9001361657846031]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.6999615879244137, 0.2228728995351444, 0.12]
          orientation: [0, 0, 0.4356086351836859, 0.9001361657846031]
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [-0.08425258538940023, 0.8433631334419575, 0.12]
          orientation: [0, 0, 0.4356086351836859, 0.9001361657846031]
      id: leg_fr
    - primitive_poses:
        - position: [0.4940015714395506, 0.7683822684826951, -0.35]
          orientation: [0, 0, 0.4356086351836859, 0.9001361657846031]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_bottom
    - primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      id: shelf_middle
      primitive_poses:
        - orientation: [0, 0, 0.4356086351836859, 0.9001361657846031]
          position: [0.4940015714395506, 0.7683822684826951, 0.15]
    - primitive_poses:
        - orientation: [0, 0, 0.4356086351836859, 0.9001361657846031]
          position: [0.4940015714395506, 0.7683822684826951, -0.09999999999999998]
      id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - position: [0.4940015714395506, 0.7683822684826951, 0.4000000000000001]
          orientation: [0, 0, 0.4356086351836859, 0.9001361657846031]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_middle_top
    - primitive_poses:
        - position: [0.4940015714395506, 0.7683822684826951, 0.6500000000000001]
          orientation: [0, 0, 0.4356086351836859, 0.9001361657846031]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4940015714395506, 0.7683822684826951, 0.9000000000000001]
          orientation: [0, 0, 0.4356086351836859, 0.9001361657846031]
    - id: shelf_vert
      primitives:
        - dimensions: [0.62, 0.04, 1.4]
          type: box
      primitive_poses:
        - position: [0.4940015714395506, 0.7683822684826951, 0.2000000000000001]
          orientation: [0, 0, 0.4356086351836859, 0.9001361657846031]
robot_model_name: panda
fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world