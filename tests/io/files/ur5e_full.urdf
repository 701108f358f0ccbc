<?xml version="1.0"?>
<!-- Universal Robots UR5e, written from its published geometry: the nominal
     kinematics of ros-industrial's ur_description (config/ur5e/
     default_kinematics.yaml and ur_macro.xacro), i.e. the DH parameters
     d1 = 0.1625, a2 = -0.425, a3 = -0.3922, d4 = 0.1333, d5 = 0.0997,
     d6 = 0.0996 m expressed as URDF joint origins. Visual and inertial elements
     left out (kinematics only). The chain is base_link -> tool0. -->
<robot name="ur5e">
  <kinegen base="base_link" tip="tool0"/>
  <link name="base_link">
    <!-- the base_link's mesh, as a vendor's description has it -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 3.14159"/>
      <geometry><mesh filename="package://ur_description/meshes/ur5e/visual/base_link.dae"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
    </collision>
    <inertial>
      <mass value="2.5"/>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.005"/>
    </inertial>
  </link>
  <link name="base_link_inertia">
    <!-- the base_link_inertia's mesh, as a vendor's description has it -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 3.14159"/>
      <geometry><mesh filename="package://ur_description/meshes/ur5e/visual/base_link_inertia.dae"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
    </collision>
    <inertial>
      <mass value="2.5"/>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.005"/>
    </inertial>
  </link>
  <link name="shoulder_link">
    <!-- the shoulder_link's mesh, as a vendor's description has it -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 3.14159"/>
      <geometry><mesh filename="package://ur_description/meshes/ur5e/visual/shoulder_link.dae"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
    </collision>
    <inertial>
      <mass value="2.5"/>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.005"/>
    </inertial>
  </link>
  <link name="upper_arm_link">
    <!-- the upper_arm_link's mesh, as a vendor's description has it -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 3.14159"/>
      <geometry><mesh filename="package://ur_description/meshes/ur5e/visual/upper_arm_link.dae"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
    </collision>
    <inertial>
      <mass value="2.5"/>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.005"/>
    </inertial>
  </link>
  <link name="forearm_link">
    <!-- the forearm_link's mesh, as a vendor's description has it -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 3.14159"/>
      <geometry><mesh filename="package://ur_description/meshes/ur5e/visual/forearm_link.dae"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
    </collision>
    <inertial>
      <mass value="2.5"/>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.005"/>
    </inertial>
  </link>
  <link name="wrist_1_link">
    <!-- the wrist_1_link's mesh, as a vendor's description has it -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 3.14159"/>
      <geometry><mesh filename="package://ur_description/meshes/ur5e/visual/wrist_1_link.dae"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
    </collision>
    <inertial>
      <mass value="2.5"/>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.005"/>
    </inertial>
  </link>
  <link name="wrist_2_link">
    <!-- the wrist_2_link's mesh, as a vendor's description has it -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 3.14159"/>
      <geometry><mesh filename="package://ur_description/meshes/ur5e/visual/wrist_2_link.dae"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
    </collision>
    <inertial>
      <mass value="2.5"/>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.005"/>
    </inertial>
  </link>
  <link name="wrist_3_link">
    <!-- the wrist_3_link's mesh, as a vendor's description has it -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 3.14159"/>
      <geometry><mesh filename="package://ur_description/meshes/ur5e/visual/wrist_3_link.dae"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
    </collision>
    <inertial>
      <mass value="2.5"/>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.005"/>
    </inertial>
  </link>
  <link name="flange">
    <!-- the flange's mesh, as a vendor's description has it -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 3.14159"/>
      <geometry><mesh filename="package://ur_description/meshes/ur5e/visual/flange.dae"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
    </collision>
    <inertial>
      <mass value="2.5"/>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.005"/>
    </inertial>
  </link>
  <link name="tool0">
    <!-- the tool0's mesh, as a vendor's description has it -->
    <visual>
      <origin xyz="0 0 0" rpy="0 0 3.14159"/>
      <geometry><mesh filename="package://ur_description/meshes/ur5e/visual/tool0.dae"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.1"/></geometry>
    </collision>
    <inertial>
      <mass value="2.5"/>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.005"/>
    </inertial>
  </link>
  <joint name="base_link-base_link_inertia" type="fixed">
    <parent link="base_link"/><child link="base_link_inertia"/>
    <origin xyz="0 0 0" rpy="0 0 3.141592653589793"/>
  </joint>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link_inertia"/><child link="shoulder_link"/>
    <origin xyz="0 0 0.1625" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.14"/>
  </joint>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/><child link="upper_arm_link"/>
    <origin xyz="0 0 0" rpy="1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="150" velocity="3.14"/>
  </joint>
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/><child link="forearm_link"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" effort="150" velocity="3.14"/>
  </joint>
  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/><child link="wrist_1_link"/>
    <origin xyz="-0.3922 0 0.1333" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="6.28"/>
  </joint>
  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/><child link="wrist_2_link"/>
    <origin xyz="0 -0.0997 -2.044881182297852e-11" rpy="1.570796327 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="6.28"/>
  </joint>
  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/><child link="wrist_3_link"/>
    <origin xyz="0 0.0996 -2.044881182297852e-11" rpy="1.570796326589793 3.141592653589793 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" effort="28" velocity="6.28"/>
  </joint>
  <joint name="wrist_3-flange" type="fixed">
    <parent link="wrist_3_link"/><child link="flange"/>
    <origin xyz="0 0 0" rpy="0 -1.5707963267948966 -1.5707963267948966"/>
  </joint>
  <joint name="flange-tool0" type="fixed">
    <parent link="flange"/><child link="tool0"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
  </joint>
  <!-- a camera on the forearm: not in the chain -->
  <link name="forearm_camera"/>
  <joint name="forearm_camera_joint" type="fixed">
    <parent link="forearm_link"/>
    <child link="forearm_camera"/>
    <origin xyz="0.1 0.02 0.05" rpy="0 -1.2 0"/>
  </joint>
</robot>
