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
robot_model_name: panda
robot_state:
  multi_dof_joint_state:
    wrench: []
    twist: []
    transforms: [{rotation: [0, 0, 0, 1], translation: [0, 0, 0]}]
    joint_names: [virtual_joint]
  joint_state:
    position: [0, 0, 0, 0, 0, 0, 0, 0, 0]
    name: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7, panda_finger_joint1, panda_finger_joint2]
name: ""
fixed_frame_transforms:
  - transform:
      translation: [0, 0, 0]
      rotation: [0, 0, 0, 1]
    child_frame_id: world
world:
  collision_objects:
    - primitive_poses:
        - orientation: [0, 0, 0.4447417670803366, 0.8956588416435466]
          position: [0.3094974856049048, 0.9247248301594088, -0.26]
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
      id: Can1
    - primitive_poses:
        - orientation: [0, 0, 0.4447417670803366, 0.8956588416435466]
          position: [0.1137970251774188, 0.6966304956101464, 0.74]
      id: Can10
      primitives:
        - dimensions: [0.14, 0.03]
          type: cylinder
    - primitive_poses:
        - position: [0.1067271419532101, 0.7019941774311206, -0.26]
          orientation: [0, 0, 0.4447417670803366, 0.8956588416435466]
      id: Can2
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
    - id: Can3
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8716072376480625, 0.4982711303157805, -0.01000000000000001]
          orientation: [0, 0, 0.4447417670803366, 0.8956588416435466]
    - id: Can4
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5803687394019799, 0.3426582810199761, -0.01000000000000001]
          orientation: [0, 0, 0.4447417670803366, 0.8956588416435466]
    - id: Can5
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.4628729621305858, 0.8083640319488943, 0.24]
          orientation: [0, 0, 0.4447417670803366, 0.8956588416435466]
    - id: Can6
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.241825000414381, 0.5994999912471852, 0.24]
          orientation: [0, 0, 0.4447417670803366, 0.8956588416435466]
    - id: Can7
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.8135278262943295, 0.5423340197542079, 0.49]
          orientation: [0, 0, 0.4447417670803366, 0.8956588416435466]
    - id: Can8
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.7341211253481756, 0.2260115343513532, 0.49]
          orientation: [0, 0, 0.4447417670803366, 0.8956588416435466]
    - id: Can9
      primitives:
        - type: cylinder
          dimensions: [0.14, 0.03]
      primitive_poses:
        - position: [0.5290460336778653, 0.7581607556513719, 0.74]
          orientation: [0, 0, 0.4447417670803366, 0.8956588416435466]
    - id: leg_bl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [1.109647162824555, 0.5687220518394406, 0.12]
          orientation: [0, 0, 0.4447417670803366, 0.8956588416435466]
    - id: leg_br
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.3129733709571983, 1.17313157306796, 0.12]
          orientation: [0, 0, 0.4447417670803366, 0.8956588416435466]
    - id: leg_fl
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [0.747001450087443, 0.09071777671902674, 0.12]
          orientation: [0, 0, 0.4447417670803366, 0.8956588416435466]
    - id: leg_fr
      primitives:
        - type: box
          dimensions: [0.04, 0.04, 1.64]
      primitive_poses:
        - position: [-0.04967234177991332, 0.6951272979475462, 0.12]
          orientation: [0, 0, 0.4447417670803366, 0.8956588416435466]
    - id: shelf_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.5299874105223207, 0.6319246748934935, -0.35]
          orientation: [0, 0, 0.4447417670803366, 0.8956588416435466]
    - id: shelf_middle
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.5299874105223207, 0.6319246748934935, 0.15]
          orientation: [0, 0, 0.4447417670803366, 0.8956588416435466]
    - id: shelf_middle_bottom
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - orientation: [0, 0, 0.4447417670803366, 0.8956588416435466]
          position: [0.5299874105223207, 0.6319246748934935, -0.09999999999999998]
    - id: shelf_middle_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.5299874105223207, 0.6319246748934935, 0.4000000000000001]
          orientation: [0, 0, 0.4447417670803366, 0.8956588416435466]
    - id: shelf_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.5299874105223207, 0.6319246748934935, 0.6500000000000001]
          orientation: [0, 0, 0.4447417670803366, 0.8956588416435466]
    - id: shelf_top_top
      primitives:
        - type: box
          dimensions: [0.62, 1, 0.04]
      primitive_poses:
        - position: [0.5299874105223207, 0.6319246748934935, 0.9000000000000001]
          orientation: [0, 0, 0.4447417670803366, 0.8956588416435466]
    - id: shelf_vert
      primitives:
        - type: box
          dimensions: [0.62, 0.04, 1.4]
      primitive_poses:
        - position: [0.5299874105223207, 0.6319246748934935, 0.2000000000000001]
          orientation: [0, 0, 0.4447417670803366, 0.8956588416435466]