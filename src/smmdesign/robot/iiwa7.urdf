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
      <origin xyz="-0.012100000000000003 0.0008000000000000001 0.0632" rpy="0.0 2.096236508647804 -0.06277455526732521" />
      <geometry>
        <capsule radius="0.1367" length="0.12161233490069995" />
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
      <origin xyz="0.0 -0.0123 0.1182" rpy="0.0 0.15014886183964646 -1.5792707001978672" />
      <geometry>
        <capsule radius="0.099" length="0.15777515647274767" />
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
      <origin xyz="-0.0010500000000000006 -0.0135 0.0561" rpy="0.0 1.6111958643394255 -0.0849874869239541" />
      <geometry>
        <capsule radius="0.095" length="0.04951898625779813" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0040999999999999995 0.12375 0.0221" rpy="0.0 1.3502332678093218 -1.531980880713433" />
      <geometry>
        <capsule radius="0.0911" length="0.0950730771564695" />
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
      <origin xyz="-5e-05 0.023549999999999998 0.12119999999999999" rpy="0.0 2.954593400777264 -1.5791063848076885" />
      <geometry>
        <capsule radius="0.0835" length="0.19418532385327167" />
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
      <origin xyz="0.00019999999999999998 0.05555 0.02555" rpy="0.0 1.3029885300619588 -1.5718182988458498" />
      <geometry>
        <capsule radius="0.0836" length="0.20293402868912844" />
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
      <origin xyz="-0.00015000000000000001 0.0094 0.0415" rpy="0.0 0.5669000930586353 1.5982619458592684" />
      <geometry>
        <capsule radius="0.0778" length="0.03390353963821477" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="-0.0001 0.055150000000000005 0.1758" rpy="0.0 2.9322376932356895 -1.5707963267948966" />
      <geometry>
        <capsule radius="0.0561" length="0.08035452694154822" />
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
      <origin xyz="-0.00055 0.009299999999999996 -0.0034999999999999996" rpy="0.0 2.0041149816583057 1.562599789044984" />
      <geometry>
        <capsule radius="0.0845" length="0.12098549499836747" />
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
      <origin xyz="5e-05 -0.0001 0.0066" rpy="0.0 1.5707963267948966 -0.5880026035475675" />
      <geometry>
        <capsule radius="0.0565" length="0.000360555127546399" />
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
