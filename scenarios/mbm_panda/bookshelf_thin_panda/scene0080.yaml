fixed_frame_transforms:
  - transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
    child_frame_id: world
allowed_collision_matrix:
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
  entry_names: [panda_hand, panda_leftfinger, panda_link0, panda_link1, panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, panda_rightfinger]
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.9674339109360819, 0.3167439591044576, -0.26]
          orientation: [0, 0, 0.1439261062552647, 0.9895884376538553]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6047904790733577, 0.4839141952877868, 0.74]
          orientation: [0, 0, 0.1439261062552647, 0.9895884376538553]
    - id: Can2
      primitive_poses:
        - orientation: [0, 0, 0.1439261062552647, 0.9895884376538553]
          position: [0.601610515596302, 0.4946151377937181, -0.26]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [1.065991859905852, -0.01491486434987002, -0.01000000000000001]
          orientation: [0, 0, 0.1439261062552647, 0.9895884376538553]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
    - id: Can4
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.7787091201892906, -0.1013420168415683, -0.01000000000000001]
          orientation: [0, 0, 0.1439261062552647, 0.9895884376538553]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.9044974433765294, 0.5285324043933812, 0.24]
          orientation: [0, 0, 0.1439261062552647, 0.9895884376538553]
      id: Can5
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6758957245954428, 0.2446368734908488, 0.24]
          orientation: [0, 0, 0.1439261062552647, 0.9895884376538553]
    - primitive_poses:
        - orientation: [0, 0, 0.1439261062552647, 0.9895884376538553]
          position: [1.086697671461115, -0.08459229951232428, 0.49]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can8
      primitive_poses:
        - position: [0.757536266787281, -0.03009293219761607, 0.49]
          orientation: [0, 0, 0.1439261062552647, 0.9895884376538553]
    - primitive_poses:
        - position: [0.9359987430177064, 0.422526911325749, 0.74]
          orientation: [0, 0, 0.1439261062552647, 0.9895884376538553]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can9
    - id: leg_bl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.1439261062552647, 0.9895884376538553]
          position: [1.333717968663267, -0.2137329290990322, 0.12]
    - primitive_poses:
        - orientation: [0, 0, 0.1439261062552647, 0.9895884376538553]
          position: [1.048862747409766, 0.7448376227773642, 0.12]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_br
    - id: leg_fl
      primitive_poses:
        - position: [0.7585756375374288, -0.3846460618511325, 0.12]
          orientation: [0, 0, 0.1439261062552647, 0.9895884376538553]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fr
      primitive_poses:
        - position: [0.4737204162839285, 0.573924490025264, 0.12]
          orientation: [0, 0, 0.1439261062552647, 0.9895884376538553]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitive_poses:
        - position: [0.9037191924735977, 0.1800957804631159, -0.35]
          orientation: [0, 0, 0.1439261062552647, 0.9895884376538553]
      id: shelf_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.1439261062552647, 0.9895884376538553]
          position: [0.9037191924735977, 0.1800957804631159, 0.15]
      id: shelf_middle
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.1439261062552647, 0.9895884376538553]
          position: [0.9037191924735977, 0.1800957804631159, -0.09999999999999998]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.1439261062552647, 0.9895884376538553]
          position: [0.9037191924735977, 0.1800957804631159, 0.4000000000000001]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_top
      primitive_poses:
        - position: [0.9037191924735977, 0.1800957804631159, 0.6500000000000001]
          orientation: [0, 0, 0.1439261062552647, 0.9895884376538553]
    - primitive_poses:
        - orientation: [0, 0, 0.1439261062552647, 0.9895884376538553]
          position: [0.9037191924735977, 0.1800957804631159, 0.9000000000000001]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_vert
      primitives:
        - dimensions: [0.62, 0.04, 1.4]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.1439261062552647, 0.9895884376538553]
          position: [0.9037191924735977, 0.1800957804631159, 0.2000000000000001]
name: ""
robot_model_name: panda
robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []