robot_model_name: panda
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.022690538261363, 0.9997425365930018]
          position: [1.043705398484871, 0.1642390601893033, -0.26]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.7463843307790581, 0.09844382051392916, 0.74]
          orientation: [0, 0, 0.022690538261363, 0.9997425365930018]
      id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.7376793935399778, 0.2901143078623335, -0.26]
          orientation: [0, 0, 0.022690538261363, 0.9997425365930018]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [1.066297983433155, -0.3332179172208388, -0.01000000000000001]
          orientation: [0, 0, 0.022690538261363, 0.9997425365930018]
      id: Can3
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7668946230600192, -0.3531639980354219, -0.01000000000000001]
          orientation: [0, 0, 0.022690538261363, 0.9997425365930018]
    - primitive_poses:
        - position: [1.043924477946167, 0.1594152382637118, 0.24]
          orientation: [0, 0, 0.022690538261363, 0.9997425365930018]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.022690538261363, 0.9997425365930018]
          position: [0.7397027379923635, 0.2455631058707348, 0.24]
    - primitive_poses:
        - position: [1.068359483942843, -0.378609261983998, 0.49]
          orientation: [0, 0, 0.022690538261363, 0.9997425365930018]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.022690538261363, 0.9997425365930018]
          position: [0.7584022456867209, -0.1661737802795673, 0.49]
    - primitive_poses:
        - position: [1.030637964247623, 0.4519656020191505, 0.74]
          orientation: [0, 0, 0.022690538261363, 0.9997425365930018]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can9
    - primitive_poses:
        - position: [1.272638918581058, -0.4682971236542049, 0.12]
          orientation: [0, 0, 0.022690538261363, 0.9997425365930018]
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_br
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.022690538261363, 0.9997425365930018]
          position: [1.227269526024907, 0.5306731552926143, 0.12]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.022690538261363, 0.9997425365930018]
          position: [0.673256751212967, -0.4955187591878957, 0.12]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.022690538261363, 0.9997425365930018]
          position: [0.6278873586568159, 0.5034515197589235, 0.12]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.9502631386189373, 0.01757719805235928, -0.35]
          orientation: [0, 0, 0.022690538261363, 0.9997425365930018]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.022690538261363, 0.9997425365930018]
          position: [0.9502631386189373, 0.01757719805235928, 0.15]
    - primitive_poses:
        - orientation: [0, 0, 0.022690538261363, 0.9997425365930018]
          position: [0.9502631386189373, 0.01757719805235928, -0.09999999999999998]
      id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.022690538261363, 0.9997425365930018]
          position: [0.9502631386189373, 0.01757719805235928, 0.4000000000000001]
      id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.022690538261363, 0.9997425365930018]
          position: [0.9502631386189373, 0.01757719805235928, 0.6500000000000001]
      id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_top_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.022690538261363, 0.9997425365930018]
          position: [0.9502631386189373, 0.01757719805235928, 0.9000000000000001]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - orientation: [0, 0, 0.022690538261363, 0.9997425365930018]
          position: [0.9502631386189373, 0.01757719805235928, 0.2000000000000001]
name: ""
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_state:
  multi_dof_joint_state:
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    twist: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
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