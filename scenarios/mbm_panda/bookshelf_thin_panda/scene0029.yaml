robot_state:
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
    twist: []
robot_model_name: panda
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
world:
  collision_objects:
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, -0.4618381155860937, 0.8869642354638015]
          position: [0.8409729222559578, -0.6647423494134372, -0.26]
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, -0.4618381155860937, 0.8869642354638015]
          position: [0.6004477248838465, -0.4669069369662348, 0.74]
      id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can2
      primitive_poses:
        - position: [0.6186995807727471, -0.4541323385114496, -0.26]
          orientation: [0, 0, -0.4618381155860937, 0.8869642354638015]
    - id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.4281424071783377, -0.9536852433361221, -0.01000000000000001]
          orientation: [0, 0, -0.4618381155860937, 0.8869642354638015]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.1400346288117048, -0.789153203945736, -0.01000000000000001]
          orientation: [0, 0, -0.4618381155860937, 0.8869642354638015]
      id: Can4
    - primitive_poses:
        - orientation: [0, 0, -0.4618381155860937, 0.8869642354638015]
          position: [0.8718379833889678, -0.6431396825582613, 0.24]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.6177110469398656, -0.4548242200850768, 0.24]
          orientation: [0, 0, -0.4618381155860937, 0.8869642354638015]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can7
      primitive_poses:
        - position: [0.3015713573035874, -1.042273184638782, 0.49]
          orientation: [0, 0, -0.4618381155860937, 0.8869642354638015]
    - primitive_poses:
        - orientation: [0, 0, -0.4618381155860937, 0.8869642354638015]
          position: [0.2380257739275044, -0.720568532962213, 0.49]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can8
    - primitive_poses:
        - position: [0.8620702954485758, -0.6499761539850402, 0.74]
          orientation: [0, 0, -0.4618381155860937, 0.8869642354638015]
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.3319330767519259, -1.265143236064831, 0.12]
          orientation: [0, 0, -0.4618381155860937, 0.8869642354638015]
      id: leg_bl
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.151200858949651, -0.6917321260810588, 0.12]
          orientation: [0, 0, -0.4618381155860937, 0.8869642354638015]
    - primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.01211358923833733, -0.7735825667461962, 0.12]
          orientation: [0, 0, -0.4618381155860937, 0.8869642354638015]
      id: leg_fl
    - primitive_poses:
        - position: [0.8071541929593874, -0.2001714567624241, 0.12]
          orientation: [0, 0, -0.4618381155860937, 0.8869642354638015]
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - orientation: [0, 0, -0.4618381155860937, 0.8869642354638015]
          position: [0.5695436348556566, -0.7326573464136276, -0.35]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, -0.4618381155860937, 0.8869642354638015]
          position: [0.5695436348556566, -0.7326573464136276, 0.15]
      id: shelf_middle
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, -0.4618381155860937, 0.8869642354638015]
          position: [0.5695436348556566, -0.7326573464136276, -0.09999999999999998]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - position: [0.5695436348556566, -0.7326573464136276, 0.4000000000000001]
          orientation: [0, 0, -0.4618381155860937, 0.8869642354638015]
      id: shelf_middle_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - position: [0.5695436348556566, -0.7326573464136276, 0.6500000000000001]
          orientation: [0, 0, -0.4618381155860937, 0.8869642354638015]
    - primitive_poses:
        - orientation: [0, 0, -0.4618381155860937, 0.8869642354638015]
          position: [0.5695436348556566, -0.7326573464136276, 0.9000000000000001]
      id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      id: shelf_vert
      primitive_poses:
        - position: [0.5695436348556566, -0.7326573464136276, 0.2000000000000001]
          orientation: [0, 0, -0.4618381155860937, 0.8869642354638015]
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