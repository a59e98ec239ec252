robot_model_name: panda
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
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
  multi_dof_joint_state:
    wrench: []
    joint_names: [virtual_joint]
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
name: ""
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.08012838525700332, 0.9835945344855732, -0.26]
          orientation: [0, 0, 0.528169414888496, 0.8491390164021105]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can10
      primitive_poses:
        - position: [0.05006043618558413, 0.6639572939516193, 0.74]
          orientation: [0, 0, 0.528169414888496, 0.8491390164021105]
    - primitive_poses:
        - orientation: [0, 0, 0.528169414888496, 0.8491390164021105]
          position: [-0.08134665315342615, 0.7287210255546918, -0.26]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.528169414888496, 0.8491390164021105]
          position: [0.4581156923438192, 0.7973042161422123, -0.01000000000000001]
      id: Can3
    - id: Can4
      primitive_poses:
        - orientation: [0, 0, 0.528169414888496, 0.8491390164021105]
          position: [0.3963204460054108, 0.4933037131315222, -0.01000000000000001]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [-0.01111621186730416, 1.028564258935857, 0.24]
          orientation: [0, 0, 0.528169414888496, 0.8491390164021105]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.07822802582571277, 0.6500749514955551, 0.24]
          orientation: [0, 0, 0.528169414888496, 0.8491390164021105]
    - primitive_poses:
        - position: [0.6497454846653058, 0.7028598410366678, 0.49]
          orientation: [0, 0, 0.528169414888496, 0.8491390164021105]
      id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can8
      primitive_poses:
        - position: [0.5473659565480226, 0.4188612233553884, 0.49]
          orientation: [0, 0, 0.528169414888496, 0.8491390164021105]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.2036670236315123, 0.9227087538283757, 0.74]
          orientation: [0, 0, 0.528169414888496, 0.8491390164021105]
    - primitive_poses:
        - position: [0.9177325367011363, 0.7937537181216633, 0.12]
          orientation: [0, 0, 0.528169414888496, 0.8491390164021105]
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - orientation: [0, 0, 0.528169414888496, 0.8491390164021105]
          position: [0.02075402179694492, 1.235827856474351, 0.12]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_br
    - id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.6524880536895238, 0.2555666091791484, 0.12]
          orientation: [0, 0, 0.528169414888496, 0.8491390164021105]
    - primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_fr
      primitive_poses:
        - orientation: [0, 0, 0.528169414888496, 0.8491390164021105]
          position: [-0.2444904612146677, 0.697640747531836, 0.12]
    - primitive_poses:
        - position: [0.3366210377432343, 0.7456972328267497, -0.35]
          orientation: [0, 0, 0.528169414888496, 0.8491390164021105]
      id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.528169414888496, 0.8491390164021105]
          position: [0.3366210377432343, 0.7456972328267497, 0.15]
      id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.528169414888496, 0.8491390164021105]
          position: [0.3366210377432343, 0.7456972328267497, -0.09999999999999998]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.528169414888496, 0.8491390164021105]
          position: [0.3366210377432343, 0.7456972328267497, 0.4000000000000001]
      id: shelf_middle_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.528169414888496, 0.8491390164021105]
          position: [0.3366210377432343, 0.7456972328267497, 0.6500000000000001]
      id: shelf_top
    - id: shelf_top_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.528169414888496, 0.8491390164021105]
          position: [0.3366210377432343, 0.7456972328267497, 0.9000000000000001]
    - primitive_poses:
        - orientation: [0, 0, 0.528169414888496, 0.8491390164021105]
          position: [0.3366210377432343, 0.7456972328267497, 0.2000000000000001]
      id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world