<?xml version="1.0"?>
<!-- A 6-joint arm of this project with joint axes along x, y and z and a
     prismatic joint; the chain is named by kinegen_add_robot(... BASE mount TIP flange). -->
<robot name="side_arm">
  <link name="world"/>
  <link name="mount"/>
  <link name="l1"/>
  <link name="l2"/>
  <link name="l3"/>
  <link name="l4"/>
  <link name="l5"/>
  <link name="flange"/>
  <joint name="fixed_mount" type="fixed"><parent link="world"/><child link="mount"/><origin xyz="0.1 0 0.2" rpy="0 0 0.3"/></joint>
  <joint name="j1" type="revolute"><parent link="mount"/><child link="l1"/><origin xyz="0 0 0.15" rpy="0 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.05 0.02 0.1" rpy="0 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="j3" type="prismatic"><parent link="l2"/><child link="l3"/><origin xyz="0 0 0.4" rpy="0.1 0 0"/>
    <axis xyz="0 0 1"/><limit lower="0" upper="0.3" effort="1" velocity="1"/></joint>
  <joint name="j4" type="revolute"><parent link="l3"/><child link="l4"/><origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="1 0 0"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="j5" type="continuous"><parent link="l4"/><child link="l5"/><origin xyz="0.08 0 0" rpy="0 0.2 0"/>
    <axis xyz="0 1 0"/></joint>
  <joint name="j6" type="revolute"><parent link="l5"/><child link="flange"/><origin xyz="0 0 0.06" rpy="0 0 0"/>
    <axis xyz="0 0.6 0.8"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
</robot>
