<?xml version="1.0"?>
<!-- A 6-joint chain written for the URDF oracle tests (tests/dynamics/urdf_oracle_test.cpp):
     fixed joints inside the chain (with mass on both sides), rpy origins everywhere, skew joint
     axes, a prismatic and a continuous joint, inertials with rpy origins and off-diagonal
     terms, a massless tool frame at the end. Made-up but physical numbers. -->
<robot name="oracle-chain">
  <link name="world"/>
  <joint name="mount" type="fixed">
    <parent link="world"/>
    <child link="pedestal"/>
    <origin xyz="0.1 -0.2 0.3" rpy="0.1 -0.2 0.3"/>
  </joint>
  <link name="pedestal">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="5"/>
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.05"/>
    </inertial>
  </link>
  <joint name="j1" type="revolute">
    <parent link="pedestal"/>
    <child link="l1"/>
    <origin xyz="0 0 0.2" rpy="0 0 0.4"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.5" upper="2.5" effort="120" velocity="2"/>
  </joint>
  <link name="l1">
    <inertial>
      <origin xyz="0.02 -0.01 0.08" rpy="0.3 0.2 -0.1"/>
      <mass value="3.2"/>
      <inertia ixx="0.031" ixy="0.002" ixz="-0.003" iyy="0.027" iyz="0.001" izz="0.019"/>
    </inertial>
  </link>
  <joint name="l1_bracket" type="fixed">
    <parent link="l1"/>
    <child link="l1b"/>
    <origin xyz="0.05 0.02 0.15" rpy="-0.5 0.25 0.7"/>
  </joint>
  <link name="l1b">
    <inertial>
      <origin xyz="0.01 0.03 -0.02" rpy="0.15 -0.35 0.05"/>
      <mass value="1.1"/>
      <inertia ixx="0.004" ixy="-0.0005" ixz="0.0003" iyy="0.006" iyz="-0.0002" izz="0.005"/>
    </inertial>
  </link>
  <joint name="j2" type="revolute">
    <parent link="l1b"/>
    <child link="l2"/>
    <origin xyz="0.1 -0.05 0.12" rpy="0.6 -0.3 0.2"/>
    <axis xyz="0.48 0.6 0.64"/>
    <limit lower="-1.5" upper="2" effort="80" velocity="2.5"/>
  </joint>
  <link name="l2">
    <inertial>
      <origin xyz="0.2 0.01 -0.03" rpy="0 0.1 0.2"/>
      <mass value="2.4"/>
      <inertia ixx="0.006" ixy="0.001" ixz="0.0008" iyy="0.041" iyz="-0.0006" izz="0.039"/>
    </inertial>
  </link>
  <joint name="j3" type="prismatic">
    <parent link="l2"/>
    <child link="l3"/>
    <origin xyz="0.35 0 0.02" rpy="0.2 0.4 -0.3"/>
    <axis xyz="0 0.6 -0.8"/>
    <limit lower="-0.1" upper="0.25" effort="300" velocity="0.5"/>
  </joint>
  <link name="l3">
    <inertial>
      <origin xyz="0.03 -0.02 0.05" rpy="-0.2 0.1 0.3"/>
      <mass value="1.7"/>
      <inertia ixx="0.012" ixy="-0.001" ixz="0.002" iyy="0.009" iyz="0.0015" izz="0.008"/>
    </inertial>
  </link>
  <joint name="j4" type="continuous">
    <parent link="l3"/>
    <child link="l4"/>
    <origin xyz="0.08 0.04 0.1" rpy="-0.7 0.1 0.5"/>
    <axis xyz="1 0 0"/>
    <limit effort="40" velocity="3"/>
  </joint>
  <link name="l4">
    <inertial>
      <origin xyz="0.06 0.01 0" rpy="0 0 0"/>
      <mass value="0.9"/>
      <inertia ixx="0.0011" ixy="0.0001" ixz="0" iyy="0.0024" iyz="-0.0001" izz="0.0021"/>
    </inertial>
  </link>
  <joint name="l4_sensor_mount" type="fixed">
    <parent link="l4"/>
    <child link="l4_sensor"/>
    <origin xyz="0.12 0 0.01" rpy="0.3 -0.6 0.9"/>
  </joint>
  <link name="l4_sensor">
    <inertial>
      <origin xyz="0 0 0.015" rpy="0.5 0 0"/>
      <mass value="0.35"/>
      <inertia ixx="0.0003" ixy="0.00002" ixz="-0.00001" iyy="0.0004" iyz="0.00003" izz="0.0002"/>
    </inertial>
  </link>
  <joint name="j5" type="revolute">
    <parent link="l4_sensor"/>
    <child link="l5"/>
    <origin xyz="0 0.02 0.04" rpy="0.2 0.3 -0.4"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-3" upper="3" effort="20" velocity="4"/>
  </joint>
  <link name="l5">
    <inertial>
      <origin xyz="0.01 0.02 0.03" rpy="0.1 0.2 0.3"/>
      <mass value="0.5"/>
      <inertia ixx="0.0005" ixy="0.00005" ixz="0.00002" iyy="0.0006" iyz="-0.00004" izz="0.0004"/>
    </inertial>
  </link>
  <joint name="j6" type="revolute">
    <parent link="l5"/>
    <child link="l6"/>
    <origin xyz="0.03 -0.01 0.06" rpy="-0.3 0.2 0.1"/>
    <axis xyz="0.6 0 0.8"/>
    <limit lower="-3" upper="3" effort="10" velocity="5"/>
  </joint>
  <link name="l6">
    <inertial>
      <origin xyz="0 0.01 0.02" rpy="0 0 0.4"/>
      <mass value="0.25"/>
      <inertia ixx="0.0002" ixy="0" ixz="0.00001" iyy="0.00025" iyz="0" izz="0.00015"/>
    </inertial>
  </link>
  <joint name="tcp_joint" type="fixed">
    <parent link="l6"/>
    <child link="tcp"/>
    <origin xyz="0.02 0.03 0.09" rpy="0.4 -0.2 0.6"/>
  </joint>
  <link name="tcp"/>
</robot>
