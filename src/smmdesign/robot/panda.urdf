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
      <origin xyz="-0.1249 -0.02785 0.02075" rpy="0.0 1.2709406745726228 -1.558730547345713" />
      <geometry>
        <capsule radius="0.0708" length="0.06940158499630969" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="-0.00525 -0.00825 0.1286" rpy="0.0 1.6080622216756242 -1.843121175785926" />
      <geometry>
        <capsule radius="0.0632" length="0.11272967666058481" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.03275 0.007949999999999999 -0.00015000000000000001" rpy="0.0 1.5790952436110868 -1.6135817017921992" />
      <geometry>
        <capsule radius="0.0434" length="0.15664874720214012" />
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
      <origin xyz="-0.00015 -0.047599999999999996 0.0052" rpy="0.0 1.5484123569423254 1.5651993703135296" />
      <geometry>
        <capsule radius="0.0625" length="0.05361427048836904" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="-0.00605 0.0021 -0.15865" rpy="0.0 3.01675242350816 -1.9173351912288383" />
      <geometry>
        <capsule radius="0.0686" length="0.030739225754725832" />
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
      <origin xyz="0.0001 0.00945 0.04565" rpy="0.0 0.0013793094702064883 -1.5707963267948966" />
      <geometry>
        <capsule radius="0.0598" length="0.07250006896548444" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.00015000000000000001 -0.15789999999999998 -0.01305" rpy="0.0 0.8675932736684432 -1.5562624665045364" />
      <geometry>
        <capsule radius="0.0632" length="0.13530979269808965" />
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
      <origin xyz="-0.0108 -0.00345 -0.0922" rpy="0.0 0.48872397861926614 -2.8311339655394643" />
      <geometry>
        <capsule radius="0.0598" length="0.05368472780968531" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.10355 -0.0013499999999999999 0.0198" rpy="0.0 2.330087834315887 -0.11108677441208065" />
      <geometry>
        <capsule radius="0.0309" length="0.07088822187077343" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.08910000000000001 0.0917 0.0115" rpy="0.0 2.185494779975333 -0.04073831801353157" />
      <geometry>
        <capsule radius="0.051" length="0.0901662908186868" />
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
      <origin xyz="-0.08524999999999999 0.0935 -0.0007" rpy="0.0 1.6115260460683607 -1.7002060381905106" />
      <geometry>
        <capsule radius="0.0603" length="0.04420599506854246" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0227 -0.01865 0.0012000000000000001" rpy="0.0 1.5602420503256638 0.7116314147698835" />
      <geometry>
        <capsule radius="0.0304" length="0.07580006596303199" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.0084 -0.011300000000000001 0.09234999999999999" rpy="0.0 1.6142731609473604 0.5756269977603662" />
      <geometry>
        <capsule radius="0.0511" length="0.08973120973217735" />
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
      <origin xyz="-0.0008 0.0634 0.0031999999999999997" rpy="0.0 1.607701846041365 1.5480729659532555" />
      <geometry>
        <capsule radius="0.0549" length="0.07046616209217016" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="-0.0018 0.0301 -0.22835" rpy="0.0 1.911308279197669 -1.5258439310302445" />
      <geometry>
        <capsule radius="0.0641" length="0.06138281518470785" />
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
      <origin xyz="0.0516 0.0023 0.00295" rpy="0.0 1.7046053658216866 0.03651344474687643" />
      <geometry>
        <capsule radius="0.0845" length="0.04422454069857593" />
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
      <origin xyz="0.0036000000000000003 -0.014000000000000002 0.07644999999999999" rpy="0.0 1.2192892293889106 -1.2101695101640955" />
      <geometry>
        <capsule radius="0.0536" length="0.05373015912874258" />
      </geometry>
    </collision>
    <collision>
      <origin xyz="0.05795 0.057499999999999996 0.08635" rpy="0.0 1.5924366305487005 -0.8171895687519248" />
      <geometry>
        <capsule radius="0.0144" length="0.06007778291515092" />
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
