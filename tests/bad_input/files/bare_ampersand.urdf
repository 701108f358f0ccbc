<?xml version="1.0"?>
<robot name="amp">
  <kinegen base="base" tip="tip"/>
  <link name="base"/>
  <link name="tip"/>
  <joint name="j1" type="revolute"><parent link="b&se"/><child link="tip"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
