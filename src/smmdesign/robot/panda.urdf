<?xml version="1.0"?>
<robot name="panda">
  <!-- panda for smmdesign: the arm of pybullet_data/franka_panda/panda.urdf (links, joints and inertials copied unchanged; licence: Apache-2.0, pybullet_data/franka_panda/LICENSE.txt). Collision shapes are capsules fitted to the source's collision meshes (tools/fit_capsules.py --robot), visual shapes the source's meshes in the installed pybullet_data (package://pybullet_data/..., resolved by smmdesign.robot.pybullet_meshes). Written by tools/make_description.py; do not edit. -->
  <link name="panda_link0">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0.05" />
      <mass value="2.9" />
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1" />
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://pybullet_data/franka_panda/meshes/collision/link0.obj" />
      </geometry>
      <material name="panda_white">
        <color rgba="1. 1. 1. 1." />
      </material>
    </visual>
    <collision>
      <origin xyz="-0.0297 -0.0005 0.0348" rpy="0.0 0.9907969171783538 0.0038313988765878433" />
      <geometry>
        <capsule radius="0.1094" length="0.06240608944646348" />
      </geometry>
    </collision>
  </link>
  <link name="panda_link1">
    <inertial>
      <origin rpy="0 0 0" xyz="0 -0.04 -0.05" />
      <mass value="2.7" />
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1" />
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://pybullet_data/franka_panda/meshes/visual/link1.obj" />
      </geometry>
      <material name="panda_white" />
    </visual>
    <collision>
      <origin xyz="-0.00055 -0.012799999999999999 -0.0875" rpy="0.0 3.0125596254326688 1.6014884401649152" />
      <geometry>
        <capsule radius="0.0668" length="0.17727371491566368" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="-0.0006 -0.03715 -0.08474999999999999" rpy="0.0 2.6555026964766295 1.586264706226165" />
      <geometry>
        <capsule radius="0.0669" length="0.19374183853778204" />
      </geometry>
    </collision>
  </link>
  <link name="panda_link2">
    <inertial>
      <origin rpy="0 0 0" xyz="0 -0.04 0.06" />
      <mass value="2.73" />
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1" />
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://pybullet_data/franka_panda/meshes/visual/link2.obj" />
      </geometry>
      <material name="panda_white" />
    </visual>
    <collision>
      <origin xyz="-0.0003 -0.06535 0.0308" rpy="0.0 1.899818802233253 -1.5707963267948966" />
      <geometry>
        <capsule radius="0.0796" length="0.169597435122115" />
      </geometry>
    </collision>
  </link>
  <link name="panda_link3">
    <inertial>
      <origin rpy="0 0 0" xyz="0.01 0.01 -0.05" />
      <mass value="2.04" />
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1" />
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://pybullet_data/franka_panda/meshes/visual/link3.obj" />
      </geometry>
      <material name="panda_red">
        <color rgba="1. 1. 1. 1." />
      </material>
    </visual>
    <collision>
      <origin xyz="0.03735 0.020249999999999997 -0.03735" rpy="0.0 0.9875638364313623 0.4860115830461766" />
      <geometry>
        <capsule radius="0.0838" length="0.09823415902831356" />
      </geometry>
    </collision>
  </link>
  <link name="panda_link4">
    <inertial>
      <origin rpy="0 0 0" xyz="-0.03 0.03 0.02" />
      <mass value="2.08" />
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1" />
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://pybullet_data/franka_panda/meshes/visual/link4.obj" />
      </geometry>
      <material name="panda_white" />
    </visual>
    <collision>
      <origin xyz="-0.0417 0.04215 0.0212" rpy="0.0 1.2070516239359506 -0.7734184687171057" />
      <geometry>
        <capsule radius="0.08" length="0.10737080608806103" />
      </geometry>
    </collision>
  </link>
  <link name="panda_link5">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0.04 -0.12" />
      <mass value="3" />
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1" />
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://pybullet_data/franka_panda/meshes/visual/link5.obj" />
      </geometry>
      <material name="panda_white" />
    </visual>
    <collision>
      <origin xyz="4.9999999999999996e-05 0.0366 -0.1172" rpy="0.0 0.23280179017580932 1.5871585028371697" />
      <geometry>
        <capsule radius="0.0728" length="0.23843198191517848" />
      </geometry>
    </collision>
  </link>
  <link name="panda_link6">
    <inertial>
      <origin rpy="0 0 0" xyz="0.04 0 0" />
      <mass value="1.3" />
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1" />
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://pybullet_data/franka_panda/meshes/visual/link6.obj" />
      </geometry>
      <material name="panda_white" />
    </visual>
    <collision>
      <origin xyz="0.04725 -0.0035499999999999998 0.004050000000000001" rpy="0.0 1.6635876675100691 -0.15898940700188077" />
      <geometry>
        <capsule radius="0.0643" length="0.08310108302543355" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0827 0.04875 5.000000000000002e-05" rpy="0.0 1.7111485848428643 -0.018113960611433718" />
      <geometry>
        <capsule radius="0.0491" length="0.027878665678256555" />
      </geometry>
    </collision>
  </link>
  <link name="panda_link7">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0.08" />
      <mass value=".2" />
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1" />
    </inertial>
    <visual>
      <geometry>
        <mesh filename="package://pybullet_data/franka_panda/meshes/collision/link7.obj" />
      </geometry>
      <material name="panda_white" />
    </visual>
    <collision>
      <origin xyz="-0.0002499999999999998 -9.999999999999983e-05 0.0775" rpy="0.0 1.5707963267948966 0.8016129584018504" />
      <geometry>
        <capsule radius="0.0543" length="0.0130831953283592" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.04115 0.03825 0.07769999999999999" rpy="0.0 1.43855102417485 -0.9428150361240392" />
      <geometry>
        <capsule radius="0.0505" length="0.009100549433962764" />
      </geometry>
    </collision>
  </link>
  <link name="panda_link8">
    <inertial>
      <origin rpy="0 0 0" xyz="0 0 0" />
      <mass value="0.0" />
      <inertia ixx="0.1" ixy="0" ixz="0" iyy="0.1" iyz="0" izz="0.1" />
    </inertial>
  </link>
  <joint name="panda_joint1" type="revolute">
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-2.8973" soft_upper_limit="2.8973" />
    <origin rpy="0 0 0" xyz="0 0 0.333" />
    <parent link="panda_link0" />
    <child link="panda_link1" />
    <axis xyz="0 0 1" />
    <limit effort="87" lower="-2.9671" upper="2.9671" velocity="2.1750" />
  </joint>
  <joint name="panda_joint2" type="revolute">
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-1.7628" soft_upper_limit="1.7628" />
    <origin rpy="-1.57079632679 0 0" xyz="0 0 0" />
    <parent link="panda_link1" />
    <child link="panda_link2" />
    <axis xyz="0 0 1" />
    <limit effort="87" lower="-1.8326" upper="1.8326" velocity="2.1750" />
  </joint>
  <joint name="panda_joint3" type="revolute">
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-2.8973" soft_upper_limit="2.8973" />
    <origin rpy="1.57079632679 0 0" xyz="0 -0.316 0" />
    <parent link="panda_link2" />
    <child link="panda_link3" />
    <axis xyz="0 0 1" />
    <limit effort="87" lower="-2.9671" upper="2.9671" velocity="2.1750" />
  </joint>
  <joint name="panda_joint4" type="revolute">
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-3.0718" soft_upper_limit="-0.0698" />
    <origin rpy="1.57079632679 0 0" xyz="0.0825 0 0" />
    <parent link="panda_link3" />
    <child link="panda_link4" />
    <axis xyz="0 0 1" />
    <limit effort="87" lower="-3.1416" upper="0.0" velocity="2.1750" />
  </joint>
  <joint name="panda_joint5" type="revolute">
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-2.8973" soft_upper_limit="2.8973" />
    <origin rpy="-1.57079632679 0 0" xyz="-0.0825 0.384 0" />
    <parent link="panda_link4" />
    <child link="panda_link5" />
    <axis xyz="0 0 1" />
    <limit effort="12" lower="-2.9671" upper="2.9671" velocity="2.6100" />
  </joint>
  <joint name="panda_joint6" type="revolute">
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-0.0175" soft_upper_limit="3.7525" />
    <origin rpy="1.57079632679 0 0" xyz="0 0 0" />
    <parent link="panda_link5" />
    <child link="panda_link6" />
    <axis xyz="0 0 1" />
    <limit effort="12" lower="-0.0873" upper="3.8223" velocity="2.6100" />
  </joint>
  <joint name="panda_joint7" type="revolute">
    <safety_controller k_position="100.0" k_velocity="40.0" soft_lower_limit="-2.8973" soft_upper_limit="2.8973" />
    <origin rpy="1.57079632679 0 0" xyz="0.088 0 0" />
    <parent link="panda_link6" />
    <child link="panda_link7" />
    <axis xyz="0 0 1" />
    <limit effort="12" lower="-2.9671" upper="2.9671" velocity="2.6100" />
  </joint>
  <joint name="panda_joint8" type="fixed">
    <origin rpy="0 0 0" xyz="0 0 0.107" />
    <parent link="panda_link7" />
    <child link="panda_link8" />
    <axis xyz="0 0 0" />
  </joint>
</robot>
