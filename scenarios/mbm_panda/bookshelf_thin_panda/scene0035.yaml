robot_model_name: panda
world:
  collision_objects:
    - id: Can1
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4488735257914962, 0.8935952986914776]
          position: [0.3947485104898588, 0.8016184500908399, -0.26]
    - primitive_poses:
        - orientation: [0, 0, 0.4488735257914962, 0.8935952986914776]
          position: [0.05123002042117458, 0.6833085941136849, 0.74]
      id: Can10
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.4488735257914962, 0.8935952986914776]
          position: [0.1303448612923228, 0.6244302350658112, -0.26]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4488735257914962, 0.8935952986914776]
          position: [0.5883612094916268, 0.6575292010633386, -0.01000000000000001]
    - primitive_poses:
        - position: [0.4267353130555439, 0.4038523606098886, -0.01000000000000001]
          orientation: [0, 0, 0.4488735257914962, 0.8935952986914776]
      id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - primitive_poses:
        - orientation: [0, 0, 0.4488735257914962, 0.8935952986914776]
          position: [0.2526972119716843, 0.907334991580085, 0.24]
      id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4488735257914962, 0.8935952986914776]
          position: [-0.03922046971803797, 0.7506231001637736, 0.24]
    - primitive_poses:
        - position: [0.6660275671149344, 0.5997288232867676, 0.49]
          orientation: [0, 0, 0.4488735257914962, 0.8935952986914776]
      id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - orientation: [0, 0, 0.4488735257914962, 0.8935952986914776]
          position: [0.4353260753782353, 0.397458996445077, 0.49]
    - primitive_poses:
        - orientation: [0, 0, 0.4488735257914962, 0.8935952986914776]
          position: [0.2000126200741595, 0.946543593706774, 0.74]
      id: Can9
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - orientation: [0, 0, 0.4488735257914962, 0.8935952986914776]
          position: [1.018137029727598, 0.5869914691470489, 0.12]
      id: leg_bl
      primitives:
        - dimensions: [0.04, 0.04, 1.64]
          type: box
    - primitive_poses:
        - orientation: [0, 0, 0.4488735257914962, 0.8935952986914776]
          position: [0.2159144850189011, 1.184016584834071, 0.12]
      id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.6599219603153852, 0.1056579423218305, 0.12]
          orientation: [0, 0, 0.4488735257914962, 0.8935952986914776]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - orientation: [0, 0, 0.4488735257914962, 0.8935952986914776]
          position: [-0.1423005843933121, 0.7026830580088526, 0.12]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.4488735257914962, 0.8935952986914776]
          position: [0.4379182226671432, 0.6448372635779508, -0.35]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4379182226671432, 0.6448372635779508, 0.15]
          orientation: [0, 0, 0.4488735257914962, 0.8935952986914776]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4379182226671432, 0.6448372635779508, -0.09999999999999998]
          orientation: [0, 0, 0.4488735257914962, 0.8935952986914776]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.4488735257914962, 0.8935952986914776]
          position: [0.4379182226671432, 0.6448372635779508, 0.4000000000000001]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.4379182226671432, 0.6448372635779508, 0.6500000000000001]
          orientation: [0, 0, 0.4488735257914962, 0.8935952986914776]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.4488735257914962, 0.8935952986914776]
          position: [0.4379182226671432, 0.6448372635779508, 0.9000000000000001]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - orientation: [0, 0, 0.4488735257914962, 0.8935952986914776]
          position: [0.4379182226671432, 0.6448372635779508, 0.2000000000000001]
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
  multi_dof_joint_state:
    twist: []
    wrench: []
    joint_names: [virtual_joint]
    transforms: [{translation: [0, 0, 0], rotation: [0, 0, 0, 1]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world