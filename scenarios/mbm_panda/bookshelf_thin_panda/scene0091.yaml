world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.6216439641034008, 0.7832999309931092]
          position: [0.04444442340276454, 0.9736912511189609, -0.26]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [-0.004014272790273084, 0.6769422334418365, 0.74]
          orientation: [0, 0, 0.6216439641034008, 0.7832999309931092]
      id: Can10
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.6216439641034008, 0.7832999309931092]
          position: [-0.1659990173971926, 0.714719021653803, -0.26]
      id: Can2
    - primitive_poses:
        - position: [0.6159350584810239, 0.8404127702418712, -0.01000000000000001]
          orientation: [0, 0, 0.6216439641034008, 0.7832999309931092]
      id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4080243363872368, 0.5808498803512784, -0.01000000000000001]
          orientation: [0, 0, 0.6216439641034008, 0.7832999309931092]
      id: Can4
    - primitive_poses:
        - position: [0.1087108925745723, 0.9587035385357444, 0.24]
          orientation: [0, 0, 0.6216439641034008, 0.7832999309931092]
      id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.6216439641034008, 0.7832999309931092]
          position: [0.1409662212272294, 0.6431310407233125, 0.24]
    - id: Can7
      primitive_poses:
        - orientation: [0, 0, 0.6216439641034008, 0.7832999309931092]
          position: [0.6089857518130678, 0.8420334320322913, 0.49]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [0.4605156400344622, 0.5686082778123283, 0.49]
          orientation: [0, 0, 0.6216439641034008, 0.7832999309931092]
      id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - position: [-0.1101226409360145, 1.009738147190815, 0.74]
          orientation: [0, 0, 0.6216439641034008, 0.7832999309931092]
      id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.833757316877743, 0.9949807815694174, 0.12]
          orientation: [0, 0, 0.6216439641034008, 0.7832999309931092]
    - primitive_poses:
        - position: [-0.1401100314912105, 1.222098345357037, 0.12]
          orientation: [0, 0, 0.6216439641034008, 0.7832999309931092]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - primitive_poses:
        - orientation: [0, 0, 0.6216439641034008, 0.7832999309931092]
          position: [0.6974867786051713, 0.4106603725480454, 0.12]
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      id: leg_fl
    - primitive_poses:
        - orientation: [0, 0, 0.6216439641034008, 0.7832999309931092]
          position: [-0.2763805697637822, 0.6377779363356648, 0.12]
      id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: shelf_bottom
      primitive_poses:
        - position: [0.2786883735569804, 0.8163793589525412, -0.35]
          orientation: [0, 0, 0.6216439641034008, 0.7832999309931092]
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - id: shelf_middle
      primitive_poses:
        - orientation: [0, 0, 0.6216439641034008, 0.7832999309931092]
          position: [0.2786883735569804, 0.8163793589525412, 0.15]
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - primitive_poses:
        - orientation: [0, 0, 0.6216439641034008, 0.7832999309931092]
          position: [0.2786883735569804, 0.8163793589525412, -0.09999999999999998]
      id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.6216439641034008, 0.7832999309931092]
          position: [0.2786883735569804, 0.8163793589525412, 0.4000000000000001]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.6216439641034008, 0.7832999309931092]
          position: [0.2786883735569804, 0.8163793589525412, 0.6500000000000001]
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_top_top
      primitive_poses:
        - orientation: [0, 0, 0.6216439641034008, 0.7832999309931092]
          position: [0.2786883735569804, 0.8163793589525412, 0.9000000000000001]
    - id: shelf_vert
      primitives:
        - dimensions: [0.62, 0.04, 1.4]
          type: box
      primitive_poses:
        - position: [0.2786883735569804, 0.8163793589525412, 0.2000000000000001]
          orientation: [0, 0, 0.6216439641034008, 0.7832999309931092]
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
robot_model_name: panda
name: ""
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
robot_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    wrench: []
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]