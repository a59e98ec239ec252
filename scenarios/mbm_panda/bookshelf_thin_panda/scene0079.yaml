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
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
world:
  collision_objects:
    - primitive_poses:
        - position: [0.7531974779125106, 0.6769428400537369, -0.26]
          orientation: [0, 0, 0.1685021234852722, 0.9857012906458802]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can1
    - id: Can10
      primitive_poses:
        - orientation: [0, 0, 0.1685021234852722, 0.9857012906458802]
          position: [0.5074564274659438, 0.4715949859338706, 0.74]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can2
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.5643534668941371, 0.31004041887448, -0.26]
          orientation: [0, 0, 0.1685021234852722, 0.9857012906458802]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.1685021234852722, 0.9857012906458802]
          position: [0.9688147161801506, 0.06471503472421587, -0.01000000000000001]
      id: Can3
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.6603170886731462, 0.03755943347057587, -0.01000000000000001]
          orientation: [0, 0, 0.1685021234852722, 0.9857012906458802]
      id: Can4
    - primitive_poses:
        - position: [0.7278694099133001, 0.7488598519261628, 0.24]
          orientation: [0, 0, 0.1685021234852722, 0.9857012906458802]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can5
    - id: Can6
      primitive_poses:
        - position: [0.5677447459461853, 0.3004111547767817, 0.24]
          orientation: [0, 0, 0.1685021234852722, 0.9857012906458802]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.1685021234852722, 0.9857012906458802]
          position: [0.9826931647836563, 0.02530829619918171, 0.49]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6149384648313549, 0.1664083859325707, 0.49]
          orientation: [0, 0, 0.1685021234852722, 0.9857012906458802]
    - primitive_poses:
        - position: [0.7857713496814025, 0.5844519511787033, 0.74]
          orientation: [0, 0, 0.1685021234852722, 0.9857012906458802]
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [1.228055315566312, -0.06930459495604442, 0.12]
          orientation: [0, 0, 0.1685021234852722, 0.9857012906458802]
      id: leg_bl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.1685021234852722, 0.9857012906458802]
          position: [0.8958697943743036, 0.8739094738058637, 0.12]
    - primitive_poses:
        - position: [0.6621268743091673, -0.2686159076712495, 0.12]
          orientation: [0, 0, 0.1685021234852722, 0.9857012906458802]
      id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitive_poses:
        - position: [0.3299413531171587, 0.6745981610906586, 0.12]
          orientation: [0, 0, 0.1685021234852722, 0.9857012906458802]
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      id: leg_fr
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7789983343417354, 0.3026467830673071, -0.35]
          orientation: [0, 0, 0.1685021234852722, 0.9857012906458802]
    - id: shelf_middle
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.1685021234852722, 0.9857012906458802]
          position: [0.7789983343417354, 0.3026467830673071, 0.15]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7789983343417354, 0.3026467830673071, -0.09999999999999998]
          orientation: [0, 0, 0.1685021234852722, 0.9857012906458802]
    - primitive_poses:
        - position: [0.7789983343417354, 0.3026467830673071, 0.4000000000000001]
          orientation: [0, 0, 0.1685021234852722, 0.9857012906458802]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7789983343417354, 0.3026467830673071, 0.6500000000000001]
          orientation: [0, 0, 0.1685021234852722, 0.9857012906458802]
    - primitive_poses:
        - orientation: [0, 0, 0.1685021234852722, 0.9857012906458802]
          position: [0.7789983343417354, 0.3026467830673071, 0.9000000000000001]
      id: shelf_top_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - orientation: [0, 0, 0.1685021234852722, 0.9857012906458802]
          position: [0.7789983343417354, 0.3026467830673071, 0.2000000000000001]
robot_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
robot_model_name: panda