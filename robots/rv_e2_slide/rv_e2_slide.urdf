<?xml version="1.0"?>
<!-- Mitsubishi RV-E2 stand-in (RV-2F dimensions) on a 1.0 m linear slide; see config.yaml for sources and assumptions. Collision model: one oriented box per link. -->
<robot name="rv_e2_slide">
  <link name="rail">
    <inertial><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="slide" type="prismatic">
    <parent link="rail"/>
    <child link="carriage"/>
    <origin xyz="0 0.15 0.8" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-0.500000" upper="0.500000" velocity="0.500000" effort="100"/>
  </joint>
  <link name="carriage">
    <collision name="carriage">
      <origin xyz="0 0 0.025" rpy="0 0 0"/>
      <geometry><box size="0.3 0.3 0.05"/></geometry>
    </collision>
    <inertial><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="carriage_to_base" type="fixed">
    <parent link="carriage"/>
    <child link="base_link"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
  </joint>
  <link name="base_link">
    <collision name="base_link">
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><box size="0.18 0.18 0.15"/></geometry>
    </collision>
    <inertial><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base_link"/>
    <child link="waist"/>
    <origin xyz="0 0 0.15" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-4.188790" upper="4.188790" velocity="5.235988" effort="100"/>
  </joint>
  <link name="waist">
    <collision name="waist">
      <origin xyz="0 0 0.07" rpy="0 0 0"/>
      <geometry><box size="0.14 0.16 0.13"/></geometry>
    </collision>
    <inertial><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="j2" type="revolute">
    <parent link="waist"/>
    <child link="upper_arm"/>
    <origin xyz="0 0 0.145" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.094395" upper="2.094395" velocity="2.617994" effort="100"/>
  </joint>
  <link name="upper_arm">
    <collision name="upper_arm">
      <origin xyz="0 0 0.11" rpy="0 0 0"/>
      <geometry><box size="0.08 0.1 0.25"/></geometry>
    </collision>
    <inertial><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="j3" type="revolute">
    <parent link="upper_arm"/>
    <child link="elbow"/>
    <origin xyz="0 0 0.23" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0.000000" upper="2.792527" velocity="5.235988" effort="100"/>
  </joint>
  <link name="elbow">
    <collision name="elbow">
      <origin xyz="-0.03 0 0" rpy="0 0 0"/>
      <geometry><box size="0.12 0.09 0.09"/></geometry>
    </collision>
    <inertial><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="j4" type="revolute">
    <parent link="elbow"/>
    <child link="forearm"/>
    <origin xyz="-0.05 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.490659" upper="3.490659" velocity="7.853982" effort="100"/>
  </joint>
  <link name="forearm">
    <collision name="forearm">
      <origin xyz="0 0 0.1525" rpy="0 0 0"/>
      <geometry><box size="0.07 0.07 0.165"/></geometry>
    </collision>
    <inertial><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="j5" type="revolute">
    <parent link="forearm"/>
    <child link="wrist"/>
    <origin xyz="0 0 0.27" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.094395" upper="2.094395" velocity="7.853982" effort="100"/>
  </joint>
  <link name="wrist">
    <collision name="wrist">
      <origin xyz="0 0 0.0" rpy="0 0 0"/>
      <geometry><box size="0.06 0.07 0.08"/></geometry>
    </collision>
    <inertial><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="j6" type="revolute">
    <parent link="wrist"/>
    <child link="flange"/>
    <origin xyz="0 0 0.07" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185" upper="6.283185" velocity="12.566371" effort="100"/>
  </joint>
  <link name="flange">
    <collision name="end_effector">
      <origin xyz="0 0 0.075" rpy="0 0 0"/>
      <geometry><box size="0.06 0.06 0.15"/></geometry>
    </collision>
    <inertial><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
  <joint name="tcp_joint" type="fixed">
    <parent link="flange"/>
    <child link="tcp"/>
    <origin xyz="0 0 0.12" rpy="0 0 0"/>
  </joint>
  <link name="tcp">
    <inertial><mass value="1.0"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>
  </link>
</robot>
