<?xml version="1.0"?>
<!-- xArm7 for smmdesign: kinematics of UFACTORY xarm_description (BSD) with exact
     right angles; collision and visual geometry are capsules. Written by
     tools/make_urdf.py; edit the table there, not this file. -->
<robot name="xarm7">
  <link name="link_base">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.7"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.005"/>
    </inertial>
    <visual>
      <origin xyz="-0.015 0.0 0.08" rpy="0.0 0.0 0.0"/>
      <geometry><capsule radius="0.08" length="0.04000000000000001"/></geometry>
      <material name="white"><color rgba="0.92 0.92 0.92 1"/></material>
    </visual>
    <collision>
      <origin xyz="-0.015 0.0 0.08" rpy="0.0 0.0 0.0"/>
      <geometry><capsule radius="0.08" length="0.04000000000000001"/></geometry>
    </collision>
  </link>
  <link name="link1">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="2.4"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.005"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 -0.035" rpy="0.0 0.0 0.0"/>
      <geometry><capsule radius="0.06" length="0.07"/></geometry>
      <material name="white"><color rgba="0.92 0.92 0.92 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.0 0.0 -0.035" rpy="0.0 0.0 0.0"/>
      <geometry><capsule radius="0.06" length="0.07"/></geometry>
    </collision>
  </link>
  <link name="link2">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.7"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.005"/>
    </inertial>
    <visual>
      <origin xyz="0.0 -0.075 0.03" rpy="0.0 1.1902899496825317 -1.5707963267948966"/>
      <geometry><capsule radius="0.055" length="0.16155494421403513"/></geometry>
      <material name="grey"><color rgba="0.55 0.57 0.60 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.0 -0.075 0.03" rpy="0.0 1.1902899496825317 -1.5707963267948966"/>
      <geometry><capsule radius="0.055" length="0.16155494421403513"/></geometry>
    </collision>
  </link>
  <link name="link3">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.3"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.005"/>
    </inertial>
    <visual>
      <origin xyz="0.025 0.0 -0.03" rpy="0.0 0.6947382761967034 0.0"/>
      <geometry><capsule radius="0.055" length="0.07810249675906655"/></geometry>
      <material name="white"><color rgba="0.92 0.92 0.92 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.025 0.0 -0.03" rpy="0.0 0.6947382761967034 0.0"/>
      <geometry><capsule radius="0.055" length="0.07810249675906655"/></geometry>
    </collision>
  </link>
  <link name="link4">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.6"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.005"/>
    </inertial>
    <visual>
      <origin xyz="0.04 -0.065 0.025" rpy="0.0 1.2542499357807597 -1.0191413442663497"/>
      <geometry><capsule radius="0.055" length="0.1606237840420901"/></geometry>
      <material name="grey"><color rgba="0.55 0.57 0.60 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.04 -0.065 0.025" rpy="0.0 1.2542499357807597 -1.0191413442663497"/>
      <geometry><capsule radius="0.055" length="0.1606237840420901"/></geometry>
    </collision>
  </link>
  <link name="link5">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.005"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.015 -0.07" rpy="0.0 0.21109333322274632 1.5707963267948966"/>
      <geometry><capsule radius="0.045" length="0.14317821063276354"/></geometry>
      <material name="white"><color rgba="0.92 0.92 0.92 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.0 0.015 -0.07" rpy="0.0 0.21109333322274632 1.5707963267948966"/>
      <geometry><capsule radius="0.045" length="0.14317821063276354"/></geometry>
    </collision>
  </link>
  <link name="link6">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.005"/>
    </inertial>
    <visual>
      <origin xyz="0.0375 0.015 0.0" rpy="0.0 1.5707963267948966 0.3805063771123649"/>
      <geometry><capsule radius="0.045" length="0.08077747210701756"/></geometry>
      <material name="grey"><color rgba="0.55 0.57 0.60 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.0375 0.015 0.0" rpy="0.0 1.5707963267948966 0.3805063771123649"/>
      <geometry><capsule radius="0.045" length="0.08077747210701756"/></geometry>
    </collision>
  </link>
  <link name="link7">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="0.4"/>
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.005" iyz="0" izz="0.005"/>
    </inertial>
    <visual>
      <origin xyz="0.0 0.0 -0.0125" rpy="0.0 0.0 0.0"/>
      <geometry><capsule radius="0.04" length="0.015"/></geometry>
      <material name="black"><color rgba="0.15 0.15 0.15 1"/></material>
    </visual>
    <collision>
      <origin xyz="0.0 0.0 -0.0125" rpy="0.0 0.0 0.0"/>
      <geometry><capsule radius="0.04" length="0.015"/></geometry>
    </collision>
  </link>
  <joint name="joint1" type="revolute">
    <parent link="link_base"/>
    <child link="link1"/>
    <origin xyz="0.0 0.0 0.267" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="50" velocity="3.14"/>
  </joint>
  <joint name="joint2" type="revolute">
    <parent link="link1"/>
    <child link="link2"/>
    <origin xyz="0.0 0.0 0.0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.059" upper="2.0944" effort="50" velocity="3.14"/>
  </joint>
  <joint name="joint3" type="revolute">
    <parent link="link2"/>
    <child link="link3"/>
    <origin xyz="0.0 -0.293 0.0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="50" velocity="3.14"/>
  </joint>
  <joint name="joint4" type="revolute">
    <parent link="link3"/>
    <child link="link4"/>
    <origin xyz="0.0525 0.0 0.0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.19198" upper="3.927" effort="50" velocity="3.14"/>
  </joint>
  <joint name="joint5" type="revolute">
    <parent link="link4"/>
    <child link="link5"/>
    <origin xyz="0.0775 -0.3425 0.0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="50" velocity="3.14"/>
  </joint>
  <joint name="joint6" type="revolute">
    <parent link="link5"/>
    <child link="link6"/>
    <origin xyz="0.0 0.0 0.0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.69297" upper="3.141592653589793" effort="50" velocity="3.14"/>
  </joint>
  <joint name="joint7" type="revolute">
    <parent link="link6"/>
    <child link="link7"/>
    <origin xyz="0.076 0.097 0.0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="50" velocity="3.14"/>
  </joint>
</robot>
