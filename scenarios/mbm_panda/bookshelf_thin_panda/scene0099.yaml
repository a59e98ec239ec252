robot_state:
  multi_dof_joint_state:
    twist: []
    joint_names: [virtual_joint]
    wrench: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
  joint_state:
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
world:
  collision_objects:
    - id: Can1
      primitive_poses:
        - position: [0.6542443099963579, 0.8622909326762696, -0.26]
          orientation: [0, 0, 0.3491404940952001, 0.9370703897696051]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      primitive_poses:
        - orientation: [0, 0, 0.3491404940952001, 0.9370703897696051]
          position: [0.4236955197304227, 0.6702518051143297, 0.74]
      id: Can10
    - primitive_poses:
        - orientation: [0, 0, 0.3491404940952001, 0.9370703897696051]
          position: [0.4668472395018605, 0.6203824903863826, -0.26]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can2
    - primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      id: Can3
      primitive_poses:
        - position: [1.040456261881026, 0.415955873905806, -0.01000000000000001]
          orientation: [0, 0, 0.3491404940952001, 0.9370703897696051]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6210972407874964, 0.4421197953734441, -0.01000000000000001]
          orientation: [0, 0, 0.3491404940952001, 0.9370703897696051]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.6714401603054664, 0.8424181379042009, 0.24]
          orientation: [0, 0, 0.3491404940952001, 0.9370703897696051]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4008314477689488, 0.6966752155055855, 0.24]
          orientation: [0, 0, 0.3491404940952001, 0.9370703897696051]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.977829059869765, 0.4883324944477651, 0.49]
          orientation: [0, 0, 0.3491404940952001, 0.9370703897696051]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7566071136207223, 0.2855145770215858, 0.49]
          orientation: [0, 0, 0.3491404940952001, 0.9370703897696051]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.536216247887954, 0.9986928792774711, 0.74]
          orientation: [0, 0, 0.3491404940952001, 0.9370703897696051]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.2769458790874, 0.4483032300896637, 0.12]
          orientation: [0, 0, 0.3491404940952001, 0.9370703897696051]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.6226074413151164, 1.204505060855583, 0.12]
          orientation: [0, 0, 0.3491404940952001, 0.9370703897696051]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.8232247806278483, 0.05570016742629372, 0.12]
          orientation: [0, 0, 0.3491404940952001, 0.9370703897696051]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.1688863428555649, 0.8119019981922128, 0.12]
          orientation: [0, 0, 0.3491404940952001, 0.9370703897696051]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7229161109714823, 0.6301026141409383, -0.35]
          orientation: [0, 0, 0.3491404940952001, 0.9370703897696051]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7229161109714823, 0.6301026141409383, 0.15]
          orientation: [0, 0, 0.3491404940952001, 0.9370703897696051]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7229161109714823, 0.6301026141409383, -0.09999999999999998]
          orientation: [0, 0, 0.3491404940952001, 0.9370703897696051]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7229161109714823, 0.6301026141409383, 0.4000000000000001]
          orientation: [0, 0, 0.3491404940952001, 0.9370703897696051]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7229161109714823, 0.6301026141409383, 0.6500000000000001]
          orientation: [0, 0, 0.3491404940952001, 0.9370703897696051]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.7229161109714823, 0.6301026141409383, 0.9000000000000001]
          orientation: [0, 0, 0.3491404940952001, 0.9370703897696051]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.7229161109714823, 0.6301026141409383, 0.2000000000000001]
          orientation: [0, 0, 0.3491404940952001, 0.9370703897696051]
name: ""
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
fixed_frame_transforms:
  - child_frame_id: world
    transform:
      rotation: [0, 0, 0, 1]
      translation: [0, 0, 0]