<?xml version="1.0"?>
<robot name="iiwa7">
  <!-- iiwa7 for smmdesign: the arm of pybullet_data/kuka_iiwa/model.urdf (links, joints and inertials copied unchanged; licence: BSD-2-Clause (Robert Krug & Todor Stoyanov, AASS Research Center, Orebro University), stated in the header of pybullet_data/kuka_iiwa/model.urdf). Collision shapes are capsules fitted to the source's collision meshes (tools/fit_capsules.py --robot), visual shapes the source's meshes in the installed pybullet_data (package://pybullet_data/..., resolved by smmdesign.robot.pybullet_meshes). Written by tools/make_description.py; do not edit. -->
  <material name="Grey">
    <color rgba="0.2 0.2 0.2 1.0" />
  </material>
  <material name="Orange">
    <color rgba="1.0 0.423529411765 0.0392156862745 1.0" />
  </material>
  <material name="Blue">
    <color rgba="0.5 0.7 1.0 1.0" />
  </material>
  <link name="lbr_iiwa_link_0">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.1 0 0.07" />
      <mass value="0.0" />
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.06" iyz="0" izz="0.03" />
    </inertial>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <geometry>
        <mesh filename="package://pybullet_data/kuka_iiwa/meshes/link_0.obj" />
      </geometry>
      <material name="Grey" />
    </visual>
    <collision>
      <origin xyz="0.002349999999999998 -0.00485 0.04385" rpy="0.0 1.775259716429325 -0.6817536710106502" />
      <geometry>
        <capsule radius="0.1468" length="0.2024214168510832" />
      </geometry>
    </collision>
  </link>
  <link name="lbr_iiwa_link_1">
    <inertial>
      <origin rpy="0 0 0" xyz="0 -0.03 0.12" />
      <mass value="4" />
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.09" iyz="0" izz="0.02" />
    </inertial>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <geometry>
        <mesh filename="package://pybullet_data/kuka_iiwa/meshes/link_1.obj" />
      </geometry>
      <material name="Blue" />
    </visual>
    <collision>
      <origin xyz="0.0043 -0.0147 0.0557" rpy="0.0 0.26882826184200775 -1.5938691546850405" />
      <geometry>
        <capsule radius="0.0949" length="0.09791690354581278" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="-0.00030000000000000165 -0.049 0.21345" rpy="0.0 1.6081452619855552 0.0035587038382162294" />
      <geometry>
        <capsule radius="0.0933" length="0.05623957681206359" />
      </geometry>
    </collision>
  </link>
  <link name="lbr_iiwa_link_2">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0003 0.059 0.042" />
      <mass value="4" />
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.018" iyz="0" izz="0.044" />
    </inertial>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <geometry>
        <mesh filename="package://pybullet_data/kuka_iiwa/meshes/link_2.obj" />
      </geometry>
      <material name="Blue" />
    </visual>
    <collision>
      <origin xyz="-0.003349999999999999 -0.01325 0.066" rpy="0.0 1.5020801533742694 -0.06395208079687748" />
      <geometry>
        <capsule radius="0.102" length="0.06116910985129667" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0007999999999999995 0.1364 0.02135" rpy="0.0 1.4123930432072298 -1.4165542203465082" />
      <geometry>
        <capsule radius="0.0881" length="0.11601245622776893" />
      </geometry>
    </collision>
  </link>
  <link name="lbr_iiwa_link_3">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0.03 0.13" />
      <mass value="3" />
      <inertia ixx="0.08" ixy="0" ixz="0" iyy="0.075" iyz="0" izz="0.01" />
    </inertial>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <geometry>
        <mesh filename="package://pybullet_data/kuka_iiwa/meshes/link_3.obj" />
      </geometry>
      <material name="Orange" />
    </visual>
    <collision>
      <origin xyz="0.0017499999999999998 0.0103 0.03130000000000001" rpy="0.0 2.9895871194873993 -1.5119358249211767" />
      <geometry>
        <capsule radius="0.0834" length="0.37047176680551513" />
      </geometry>
    </collision>
  </link>
  <link name="lbr_iiwa_link_4">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0.067 0.034" />
      <mass value="2.7" />
      <inertia ixx="0.03" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.029" />
    </inertial>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <geometry>
        <mesh filename="package://pybullet_data/kuka_iiwa/meshes/link_4.obj" />
      </geometry>
      <material name="Blue" />
    </visual>
    <collision>
      <origin xyz="9.999999999999996e-05 0.05975 0.0231" rpy="0.0 1.268711510139873 -1.5659724375360828" />
      <geometry>
        <capsule radius="0.0841" length="0.2171346356526291" />
      </geometry>
    </collision>
  </link>
  <link name="lbr_iiwa_link_5">
    <inertial>
      <origin rpy="0 0 0" xyz="0.0001 0.021 0.076" />
      <mass value="1.7" />
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.018" iyz="0" izz="0.005" />
    </inertial>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <geometry>
        <mesh filename="package://pybullet_data/kuka_iiwa/meshes/link_5.obj" />
      </geometry>
      <material name="Blue" />
    </visual>
    <collision>
      <origin xyz="0.0018 0.06335 0.1894" rpy="0.0 2.975325812070379 2.380982800229645" />
      <geometry>
        <capsule radius="0.0627" length="0.05171315113198964" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="-0.0001 0.02685 0.0416" rpy="0.0 1.0696378268273925 1.5820528869779453" />
      <geometry>
        <capsule radius="0.0778" length="0.060777380660900486" />
      </geometry>
    </collision>
  </link>
  <link name="lbr_iiwa_link_6">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0.0006 0.0004" />
      <mass value="1.8" />
      <inertia ixx="0.005" ixy="0" ixz="0" iyy="0.0036" iyz="0" izz="0.0047" />
    </inertial>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <geometry>
        <mesh filename="package://pybullet_data/kuka_iiwa/meshes/link_6.obj" />
      </geometry>
      <material name="Orange" />
    </visual>
    <collision>
      <origin xyz="0.0017499999999999998 0.00885 -0.0039000000000000007" rpy="0.0 1.9951834978852097 1.5716964165608247" />
      <geometry>
        <capsule radius="0.0847" length="0.1219149703686959" />
      </geometry>
    </collision>
  </link>
  <link name="lbr_iiwa_link_7">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0.02" />
      <mass value="0.3" />
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001" />
    </inertial>
    <visual>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <geometry>
        <mesh filename="package://pybullet_data/kuka_iiwa/meshes/link_7.obj" />
      </geometry>
      <material name="Grey" />
    </visual>
    <collision>
      <origin xyz="-0.0004 -0.0001 0.0063" rpy="0.0 1.8157749899217615 3.141592653589793" />
      <geometry>
        <capsule radius="0.0566" length="0.0008246211251235323" />
      </geometry>
    </collision>
  </link>
  <joint name="lbr_iiwa_joint_1" type="revolute">
    <parent link="lbr_iiwa_link_0" />
    <child link="lbr_iiwa_link_1" />
    <origin rpy="0 0 0" xyz="0 0 0.1575" />
    <axis xyz="0 0 1" />
    <limit effort="300" lower="-2.96705972839" upper="2.96705972839" velocity="10" />
    <dynamics damping="0.5" />
  </joint>
  <joint name="lbr_iiwa_joint_2" type="revolute">
    <parent link="lbr_iiwa_link_1" />
    <child link="lbr_iiwa_link_2" />
    <origin rpy="1.57079632679   0 3.14159265359" xyz="0 0 0.2025" />
    <axis xyz="0 0 1" />
    <limit effort="300" lower="-2.09439510239" upper="2.09439510239" velocity="10" />
    <dynamics damping="0.5" />
  </joint>
  <joint name="lbr_iiwa_joint_3" type="revolute">
    <parent link="lbr_iiwa_link_2" />
    <child link="lbr_iiwa_link_3" />
    <origin rpy="1.57079632679 0 3.14159265359" xyz="0 0.2045 0" />
    <axis xyz="0 0 1" />
    <limit effort="300" lower="-2.96705972839" upper="2.96705972839" velocity="10" />
    <dynamics damping="0.5" />
  </joint>
  <joint name="lbr_iiwa_joint_4" type="revolute">
    <parent link="lbr_iiwa_link_3" />
    <child link="lbr_iiwa_link_4" />
    <origin rpy="1.57079632679 0 0" xyz="0 0 0.2155" />
    <axis xyz="0 0 1" />
    <limit effort="300" lower="-2.09439510239" upper="2.09439510239" velocity="10" />
    <dynamics damping="0.5" />
  </joint>
  <joint name="lbr_iiwa_joint_5" type="revolute">
    <parent link="lbr_iiwa_link_4" />
    <child link="lbr_iiwa_link_5" />
    <origin rpy="-1.57079632679 3.14159265359 0" xyz="0 0.1845 0" />
    <axis xyz="0 0 1" />
    <limit effort="300" lower="-2.96705972839" upper="2.96705972839" velocity="10" />
    <dynamics damping="0.5" />
  </joint>
  <joint name="lbr_iiwa_joint_6" type="revolute">
    <parent link="lbr_iiwa_link_5" />
    <child link="lbr_iiwa_link_6" />
    <origin rpy="1.57079632679 0 0" xyz="0 0 0.2155" />
    <axis xyz="0 0 1" />
    <limit effort="300" lower="-2.09439510239" upper="2.09439510239" velocity="10" />
    <dynamics damping="0.5" />
  </joint>
  <joint name="lbr_iiwa_joint_7" type="revolute">
    <parent link="lbr_iiwa_link_6" />
    <child link="lbr_iiwa_link_7" />
    <origin rpy="-1.57079632679 3.14159265359 0" xyz="0 0.081 0" />
    <axis xyz="0 0 1" />
    <limit effort="300" lower="-3.05432619099" upper="3.05432619099" velocity="10" />
    <dynamics damping="0.5" />
  </joint>
</robot>
