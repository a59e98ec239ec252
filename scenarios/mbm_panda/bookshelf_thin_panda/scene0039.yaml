robot_state:
  multi_dof_joint_state:
    wrench: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    twist: []
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - orientation: [0, 0, 0.5214371243096777, 0.8532897077731885]
          position: [0.252479593970911, 0.9625996254013103, -0.26]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can10
      primitive_poses:
        - orientation: [0, 0, 0.5214371243096777, 0.8532897077731885]
          position: [-0.02733124423007691, 0.7689222494867632, 0.74]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.06051144855282378, 0.7238884280168404, -0.26]
          orientation: [0, 0, 0.5214371243096777, 0.8532897077731885]
      id: Can2
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7591516202939748, 0.7028469145682192, -0.01000000000000001]
          orientation: [0, 0, 0.5214371243096777, 0.8532897077731885]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.431465666175577, 0.533713406273998, -0.01000000000000001]
          orientation: [0, 0, 0.5214371243096777, 0.8532897077731885]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.3595331960744276, 0.9077170546135854, 0.24]
          orientation: [0, 0, 0.5214371243096777, 0.8532897077731885]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.004626800842107648, 0.7572824896192605, 0.24]
          orientation: [0, 0, 0.5214371243096777, 0.8532897077731885]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6958042028491093, 0.7353228803818271, 0.49]
          orientation: [0, 0, 0.5214371243096777, 0.8532897077731885]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6805614090254545, 0.4060108864964759, 0.49]
          orientation: [0, 0, 0.5214371243096777, 0.8532897077731885]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.1948176365850818, 0.992160858239851, 0.74]
          orientation: [0, 0, 0.5214371243096777, 0.8532897077731885]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.9955868581809074, 0.8063859394155243, 0.12]
          orientation: [0, 0, 0.5214371243096778, 0.8532897077731886]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.1057129953323138, 1.262592590198831, 0.12]
          orientation: [0, 0, 0.5214371243096778, 0.8532897077731886]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.7218628677109232, 0.2724616217063681, 0.12]
          orientation: [0, 0, 0.5214371243096778, 0.8532897077731886]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.1680109951376703, 0.7286682724896753, 0.12]
          orientation: [0, 0, 0.5214371243096778, 0.8532897077731886]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4137879315216186, 0.7675271059525998, -0.35]
          orientation: [0, 0, 0.5214371243096778, 0.8532897077731886]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4137879315216186, 0.7675271059525998, 0.15]
          orientation: [0, 0, 0.5214371243096778, 0.8532897077731886]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4137879315216186, 0.7675271059525998, -0.09999999999999998]
          orientation: [0, 0, 0.5214371243096778, 0.8532897077731886]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4137879315216186, 0.7675271059525998, 0.4000000000000001]
          orientation: [0, 0, 0.5214371243096778, 0.8532897077731886]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4137879315216186, 0.7675271059525998, 0.6500000000000001]
          orientation: [0, 0, 0.5214371243096778, 0.8532897077731886]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4137879315216186, 0.7675271059525998, 0.9000000000000001]
          orientation: [0, 0, 0.5214371243096778, 0.8532897077731886]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.4137879315216186, 0.7675271059525998, 0.2000000000000001]
          orientation: [0, 0, 0.5214371243096778, 0.8532897077731886]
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
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_model_name: panda