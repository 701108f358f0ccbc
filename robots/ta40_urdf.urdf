<?xml version="1.0"?>
<!-- Written by kinegen from robots/ta40.yaml (TA-40 hydraulic manipulator, 6R, spherical wrist (seed Table 1)). Lengths in metres. -->
<robot name="ta40_urdf">
  <kinegen base="world" tip="tool" prefer="elbow_up"/>
  <link name="world"/>
  <link name="link0"/>
  <link name="link1"/>
  <link name="link2"/>
  <link name="link3"/>
  <link name="link4"/>
  <link name="link5"/>
  <link name="link6"/>
  <link name="tool"/>
  <joint name="base_mount" type="fixed"><parent link="world"/><child link="link0"/><origin xyz="0 0 0" rpy="0 -0 0"/></joint>
  <joint name="shoulder_yaw" type="revolute"><parent link="link0"/><child link="link1"/><origin xyz="0 0 0" rpy="0 -0 0"/><axis xyz="0 0 1"/><limit lower="-0.17453292519943295" upper="1.5707963267948966" effort="0" velocity="0"/></joint>
  <joint name="shoulder_pitch" type="revolute"><parent link="link1"/><child link="link2"/><origin xyz="0.115 0 0" rpy="1.5707963267948966 -0 0"/><axis xyz="0 0 1"/><limit lower="-1.5707963267948966" upper="1.5707963267948966" effort="0" velocity="0"/></joint>
  <joint name="elbow" type="revolute"><parent link="link2"/><child link="link3"/><origin xyz="0.753 0 0" rpy="0 -0 0"/><axis xyz="0 0 1"/><limit lower="-2.6179938779914944" upper="2.6179938779914944" effort="0" velocity="0"/></joint>
  <joint name="forearm_roll" type="revolute"><parent link="link3"/><child link="link4"/><origin xyz="0.188 0 0" rpy="1.5707963267948966 -0 0"/><axis xyz="0 0 1"/><limit lower="-3.1415926535897931" upper="3.1415926535897931" effort="0" velocity="0"/></joint>
  <joint name="wrist_pitch" type="revolute"><parent link="link4"/><child link="link5"/><origin xyz="0 0 0.747" rpy="-1.5707963267948966 -0 0"/><axis xyz="0 0 1"/><limit lower="-2.0943951023931953" upper="2.0943951023931953" effort="0" velocity="0"/></joint>
  <joint name="wrist_roll" type="revolute"><parent link="link5"/><child link="link6"/><origin xyz="0 0 0" rpy="1.5707963267948966 -0 0"/><axis xyz="0 0 1"/><limit lower="-3.1415926535897931" upper="3.1415926535897931" effort="0" velocity="0"/></joint>
  <joint name="tool_mount" type="fixed"><parent link="link6"/><child link="tool"/><origin xyz="0 0 0.35999999999999999" rpy="0 -0 0"/></joint>
</robot>
