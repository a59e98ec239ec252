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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    twist: []
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
    joint_names: [virtual_joint]
    wrench: []
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.6887409792809254, 0.725007492002084]
          position: [-0.1473071343730175, 0.9432184120513393, -0.26]
      id: Can1
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - id: Can10
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.6887409792809254, 0.725007492002084]
          position: [-0.1320334924751441, 0.6420391770708818, 0.74]
    - primitive_poses:
        - orientation: [0, 0, 0.6887409792809254, 0.725007492002084]
          position: [-0.1070217944505545, 0.6407550952185755, -0.26]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.6887409792809254, 0.725007492002084]
          position: [0.5757276828594322, 0.9060983458134946, -0.01000000000000001]
      id: Can3
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.6887409792809254, 0.725007492002084]
          position: [0.2622340720561309, 0.6217977754647274, -0.01000000000000001]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can5
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.6887409792809254, 0.725007492002084]
          position: [-0.1010695440726797, 0.9408446087797395, 0.24]
    - id: Can6
      primitive_poses:
        - orientation: [0, 0, 0.6887409792809254, 0.725007492002084]
          position: [-0.1453946113115234, 0.6427251269095307, 0.24]
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can7
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - position: [0.4999429795776404, 0.9099890757459801, 0.49]
          orientation: [0, 0, 0.6887409792809254, 0.725007492002084]
    - primitive_poses:
        - orientation: [0, 0, 0.6887409792809254, 0.725007492002084]
          position: [0.3844137612795998, 0.6155251616862454, 0.49]
      id: Can8
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [-0.07234511132209777, 0.9393699179060312, 0.74]
          orientation: [0, 0, 0.6887409792809254, 0.725007492002084]
      id: Can9
    - primitive_poses:
        - orientation: [0, 0, 0.6887409792809254, 0.725007492002084]
          position: [0.6589629085437108, 1.102088510064872, 0.12]
      id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_br
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [-0.3397218315113352, 1.153360236983175, 0.12]
          orientation: [0, 0, 0.6887409792809254, 0.725007492002084]
    - id: leg_fl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
      primitive_poses:
        - position: [0.6281998723927285, 0.502877666031844, 0.12]
          orientation: [0, 0, 0.6887409792809254, 0.725007492002084]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.6887409792809254, 0.725007492002084]
          position: [-0.3704848676623175, 0.5541493929501479, 0.12]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.6887409792809254, 0.725007492002084]
          position: [0.1442390204406966, 0.8281189515075098, -0.35]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.6887409792809254, 0.725007492002084]
          position: [0.1442390204406966, 0.8281189515075098, 0.15]
    - primitive_poses:
        - position: [0.1442390204406966, 0.8281189515075098, -0.09999999999999998]
          orientation: [0, 0, 0.6887409792809254, 0.725007492002084]
      id: shelf_middle_bottom
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.6887409792809254, 0.725007492002084]
          position: [0.1442390204406966, 0.8281189515075098, 0.4000000000000001]
      id: shelf_middle_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
    - primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      id: shelf_top
      primitive_poses:
        - orientation: [0, 0, 0.6887409792809254, 0.725007492002084]
          position: [0.1442390204406966, 0.8281189515075098, 0.6500000000000001]
    - id: shelf_top_top
      primitives:
        - dimensions: [0.62, 1, 0.04]
          type: box
      primitive_poses:
        - orientation: [0, 0, 0.6887409792809254, 0.725007492002084]
          position: [0.1442390204406966, 0.8281189515075098, 0.9000000000000001]
    - primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.1442390204406966, 0.8281189515075098, 0.2000000000000001]
          orientation: [0, 0, 0.6887409792809254, 0.725007492002084]
      id: shelf_vert