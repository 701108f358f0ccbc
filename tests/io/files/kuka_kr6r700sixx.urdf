<?xml version="1.0"?>
<!-- KUKA KR 6 R700 sixx, the chain of ROS-Industrial's kuka_kr6_support URDF
     (base_link to tool0; lengths in m; joints a1, a4, a6 turn about negative
     axes), written for kinegen's OPW export test: opw_kinematics publishes its
     parameters (makeKukaKR6_R700_sixx: a1 0.025, a2 -0.035, b 0, c1 0.400,
     c2 0.315, c3 0.365, c4 0.080, offsets[1] -pi/2, sign corrections
     -1, 1, 1, -1, 1, -1). -->
<robot name="kuka_kr6r700sixx">
  <link name="base_link"/>
  <link name="link_1"/>
  <link name="link_2"/>
  <link name="link_3"/>
  <link name="link_4"/>
  <link name="link_5"/>
  <link name="link_6"/>
  <link name="tool0"/>
  <joint name="joint_a1" type="revolute">
    <parent link="base_link"/><child link="link_1"/>
    <origin xyz="0 0 0.400" rpy="0 0 0"/><axis xyz="0 0 -1"/>
    <limit lower="-2.9671" upper="2.9671" effort="0" velocity="6.2832"/>
  </joint>
  <joint name="joint_a2" type="revolute">
    <parent link="link_1"/><child link="link_2"/>
    <origin xyz="0.025 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-3.3161" upper="0.7854" effort="0" velocity="5.236"/>
  </joint>
  <joint name="joint_a3" type="revolute">
    <parent link="link_2"/><child link="link_3"/>
    <origin xyz="0.315 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.0944" upper="2.7227" effort="0" velocity="6.2832"/>
  </joint>
  <joint name="joint_a4" type="revolute">
    <parent link="link_3"/><child link="link_4"/>
    <origin xyz="0 0 0.035" rpy="0 0 0"/><axis xyz="-1 0 0"/>
    <limit lower="-3.2289" upper="3.2289" effort="0" velocity="6.6323"/>
  </joint>
  <joint name="joint_a5" type="revolute">
    <parent link="link_4"/><child link="link_5"/>
    <origin xyz="0.365 0 0" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2.0944" upper="2.0944" effort="0" velocity="6.8068"/>
  </joint>
  <joint name="joint_a6" type="revolute">
    <parent link="link_5"/><child link="link_6"/>
    <origin xyz="0.080 0 0" rpy="0 0 0"/><axis xyz="-1 0 0"/>
    <limit lower="-6.1087" upper="6.1087" effort="0" velocity="10.7338"/>
  </joint>
  <joint name="joint_a6-tool0" type="fixed">
    <parent link="link_6"/><child link="tool0"/>
    <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
  </joint>
  <kinegen base="base_link" tip="tool0"/>
</robot>
