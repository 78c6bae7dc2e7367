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
      <origin xyz="-0.0932 -0.0223 0.024650000000000002" rpy="0.0 1.3351655470896606 -0.978944627552631" />
      <geometry>
        <capsule radius="0.0699" length="0.0741037785811223" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="-0.0004499999999999999 -0.0017000000000000001 0.1261" rpy="0.0 1.5707963267948966 -1.7791848477654897" />
      <geometry>
        <capsule radius="0.0608" length="0.09812283118622292" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.03005 0.006950000000000001 0.003" rpy="0.0 1.6219271922085112 -1.6549696753710617" />
      <geometry>
        <capsule radius="0.0461" length="0.13696327975044992" />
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
      <origin xyz="-0.0002500000000000002 -0.0327 0.02645" rpy="0.0 1.5417605892159554 0.11135447388477715" />
      <geometry>
        <capsule radius="0.0474" length="0.07922386004228776" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="-0.0019499999999999995 -0.09985 0.01125" rpy="0.0 1.5882109893122824 -0.02438540917271827" />
      <geometry>
        <capsule radius="0.045" length="0.028712889091834694" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0033 0.00445 -0.1585" rpy="0.0 3.119537406896278 1.5707963267948966" />
      <geometry>
        <capsule radius="0.0705" length="0.0136033084211158" />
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
      <origin xyz="0.00055 0.0033 0.043800000000000006" rpy="0.0 0.005240578878171558 -0.5880026035475668" />
      <geometry>
        <capsule radius="0.0601" length="0.06880094476095514" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="-0.0006000000000000001 -0.15775 -0.005549999999999999" rpy="0.0 1.1883921960634811 -1.5634163869762236" />
      <geometry>
        <capsule radius="0.0642" length="0.029210614509112963" />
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
      <origin xyz="0.00055 -0.00165 -0.0843" rpy="0.0 0.08413741920137675 -2.5213431676069717" />
      <geometry>
        <capsule radius="0.0692" length="0.010236210236215341" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.08765 0.04145 0.005350000000000001" rpy="0.0 1.53888779911067 -1.5339579630091142" />
      <geometry>
        <capsule radius="0.0619" length="0.040748374200696644" />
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
      <origin xyz="-0.08175 0.08485000000000001 0.00025" rpy="0.0 1.5651618458469814 -1.497481638691626" />
      <geometry>
        <capsule radius="0.0674" length="0.017747957628978052" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="4.9999999999999914e-05 0.004 0.03365" rpy="0.0 0.06904659021947743 -0.23783592745745086" />
      <geometry>
        <capsule radius="0.0646" length="0.04921727339054857" />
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
      <origin xyz="-0.0 0.06420000000000001 0.0020499999999999997" rpy="0.0 1.606987414097833 1.5707963267948966" />
      <geometry>
        <capsule radius="0.0557" length="0.058038004789965" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="-0.00215 0.03645 -0.23015" rpy="0.0 1.74877128979695 -1.5117179754659422" />
      <geometry>
        <capsule radius="0.0637" length="0.07399587826358979" />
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
      <origin xyz="0.04425 -0.00605 0.004050000000000001" rpy="0.0 1.6565724434855686 -0.20352776506867304" />
      <geometry>
        <capsule radius="0.0615" length="0.08987875166022279" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.08345 0.04795 9.999999999999994e-05" rpy="0.0 1.7223873988767286 -0.08028681528301666" />
      <geometry>
        <capsule radius="0.0519" length="0.02648811054039151" />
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
      <origin xyz="0.0002 -0.0029500000000000004 0.0775" rpy="0.0 1.5707963267948966 -1.6635526469830404" />
      <geometry>
        <capsule radius="0.0558" length="0.004318564576337836" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0597 0.0577 0.08665" rpy="0.0 1.5691168582612525 -0.7972740896090496" />
      <geometry>
        <capsule radius="0.0144" length="0.05954267377268173" />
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
