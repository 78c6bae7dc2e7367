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
      <origin xyz="-0.019 0.0 0.06085" rpy="0.0 1.348625877679507 -3.1355686300736227" />
      <geometry>
        <capsule radius="0.1393" length="0.03403718554757429" />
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
      <origin xyz="5e-05 -0.0083 0.12015" rpy="0.0 0.10326099608575373 -1.5636535911254832" />
      <geometry>
        <capsule radius="0.1051" length="0.1358234883957852" />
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
      <origin xyz="0.00045 0.0694 0.02" rpy="0.0 1.8399184307307774 1.5700891133343005" />
      <geometry>
        <capsule radius="0.0978" length="0.1466798213797658" />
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
      <origin xyz="0.0003 0.01995 0.12665" rpy="0.0 2.93587543393841 -1.5544490092992584" />
      <geometry>
        <capsule radius="0.0834" length="0.17968878651713358" />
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
      <origin xyz="-0.0003 0.07415 0.021949999999999997" rpy="0.0 1.3306158647034112 -1.5655435845604502" />
      <geometry>
        <capsule radius="0.0829" length="0.15680312496886023" />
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
      <origin xyz="-0.0006 0.00885 0.043" rpy="0.0 0.6961428503534118 1.6463280368071507" />
      <geometry>
        <capsule radius="0.079" length="0.02893181639648642" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.00105 0.060399999999999995 0.17864999999999998" rpy="0.0 3.0853501434048227 -1.085174233497428" />
      <geometry>
        <capsule radius="0.0662" length="0.07241450131016577" />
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
      <origin xyz="5e-05 -0.0008500000000000001 -0.00295" rpy="0.0 1.4574133196846444 1.5687259363784147" />
      <geometry>
        <capsule radius="0.0814" length="0.048612241256704054" />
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
      <origin xyz="5.000000000000002e-05 0.0 0.0134" rpy="0.0 1.5707963267948966 0.0" />
      <geometry>
        <capsule radius="0.0571" length="0.0029" />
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
