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
      <origin xyz="-0.12535 0.0017999999999999995 0.02265" rpy="0.0 1.5834367887111782 1.676334932830423" />
      <geometry>
        <capsule radius="0.0473" length="0.07120182581928641" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="-0.008549999999999999 -0.013200000000000003 0.1032" rpy="0.0 1.021821955802071 1.4415213227467536" />
      <geometry>
        <capsule radius="0.0716" length="0.22460171415196278" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.04485 0.027250000000000003 -0.00135" rpy="0.0 1.5733955547193854 -1.029188119803371" />
      <geometry>
        <capsule radius="0.0361" length="0.11541901922993454" />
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
      <origin xyz="-0.00125 -0.0563 0.0183" rpy="0.0 2.88192772564207 1.677531999444032" />
      <geometry>
        <capsule radius="0.0826" length="0.010967679791095291" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="-0.00245 0.0133 -0.15635" rpy="0.0 2.561512677119195 -1.1071487177940904" />
      <geometry>
        <capsule radius="0.0666" length="0.03957347596560099" />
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
      <origin xyz="0.0 0.005549999999999999 0.043949999999999996" rpy="0.0 0.01029682121272369 -1.849095985800008" />
      <geometry>
        <capsule radius="0.0597" length="0.07070374813261317" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.00020000000000000004 -0.15855 -0.0125" rpy="0.0 0.8604782267141702 -1.553202834345419" />
      <geometry>
        <capsule radius="0.0633" length="0.1349538069118467" />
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
      <origin xyz="-0.01435 -0.0059499999999999996 -0.09340000000000001" rpy="0.0 0.5731492562816464 -2.7453275404323634" />
      <geometry>
        <capsule radius="0.0593" length="0.06736512450816075" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.10830000000000001 0.0021999999999999997 0.0161" rpy="0.0 2.122128748686087 -0.0028735553090759973" />
      <geometry>
        <capsule radius="0.0321" length="0.08170703764058516" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0891 0.09134999999999999 0.01125" rpy="0.0 2.17991029130231 -0.025739571571194844" />
      <geometry>
        <capsule radius="0.051" length="0.09001277687084207" />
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
      <origin xyz="-0.09209999999999999 0.095 -0.00375" rpy="0.0 1.7379963834164585 -2.018459506877337" />
      <geometry>
        <capsule radius="0.0601" length="0.05107494493389101" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.02555 -0.0163 0.001" rpy="0.0 1.5753456259399685 0.6328099783833359" />
      <geometry>
        <capsule radius="0.0311" length="0.08792593474055309" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0084 -0.011349999999999999 0.09245" rpy="0.0 1.6142467907164337 0.5765621626836921" />
      <geometry>
        <capsule radius="0.0511" length="0.08978563359469041" />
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
      <origin xyz="-0.00025 0.0605 0.00955" rpy="0.0 1.5920926023362048 1.5520015476723483" />
      <geometry>
        <capsule radius="0.0569" length="0.0798321990176896" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="5.000000000000002e-05 0.0237 -0.2207" rpy="0.0 1.9998339478989913 -1.6258068486707835" />
      <geometry>
        <capsule radius="0.0673" length="0.050000499997500024" />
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
      <origin xyz="0.0427 0.01025 0.0188" rpy="0.0 1.9465149364966892 -0.052451845235891095" />
      <geometry>
        <capsule radius="0.0822" length="0.12917604267045807" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.1172 0.0582 -0.0027" rpy="0.0 0.0 0.0" />
      <geometry>
        <capsule radius="0.004" length="0.0" />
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
      <origin xyz="0.00315 -0.011200000000000002 0.07680000000000001" rpy="0.0 1.3283798280574823 -1.285023980800167" />
      <geometry>
        <capsule radius="0.0534" length="0.062487198689011494" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.05855 0.0563 0.0857" rpy="0.0 1.5461610987737902 -0.8214970450778186" />
      <geometry>
        <capsule radius="0.0158" length="0.05683493643877857" />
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
