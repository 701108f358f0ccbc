<?xml version="1.0"?>
<!-- A 3-joint arm with visual meshes for kinegen view's tests: an STL the page
     draws, a COLLADA file found through package://, a file that is not a mesh, one
     that is missing, a truncated COLLADA file and one whose package:// path climbs out
     of its package (all four left out: their links keep their cylinders, and the notes say why). -->
<robot name="mesh_arm">
  <kinegen base="base_link" tip="tool0"/>
  <link name="base_link">
    <visual><geometry><mesh filename="meshes/base.stl"/></geometry></visual>
  </link>
  <link name="link1">
    <visual><origin xyz="0 0 0.05" rpy="0 0 0"/><geometry><mesh filename="package://files/meshes/arm.dae"/></geometry></visual>
  </link>
  <link name="link2">
    <visual><geometry><mesh filename="meshes/broken.stl" scale="0.001 0.001 0.001"/></geometry></visual>
  </link>
  <link name="link3">
    <visual><geometry><mesh filename="meshes/missing.stl"/></geometry></visual>
    <visual><geometry><mesh filename="meshes/truncated.dae"/></geometry></visual>
    <visual><geometry><mesh filename="package://files/../../../tests/view/files/meshes/base.stl"/></geometry></visual>
  </link>
  <link name="tool0"/>
  <joint name="j1" type="revolute">
    <parent link="base_link"/><child link="link1"/><origin xyz="0 0 0.1" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="1" velocity="1"/>
  </joint>
  <joint name="j2" type="revolute">
    <parent link="link1"/><child link="link2"/><origin xyz="0.3 0 0.05" rpy="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/>
  </joint>
  <joint name="j3" type="prismatic">
    <parent link="link2"/><child link="link3"/><origin xyz="0.25 0 0" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="0.2" effort="1" velocity="1"/>
  </joint>
  <joint name="tool_joint" type="fixed">
    <parent link="link3"/><child link="tool0"/><origin xyz="0.05 0 0" rpy="0 0 0"/>
  </joint>
</robot>
