<?xml version="1.0"?>
<!-- A mobile manipulator written for kinegen's tests: a base that stands
     slightly tilted on its wheels, a prismatic torso lift, a 7-joint arm
     (pan, lift, roll, flex, roll, flex, roll) and a tracker marker held 90 mm
     off the gripper. Eight movable joints, one of them prismatic, and fixed
     joints before the chain and after its last joint. -->
<robot name="mobile_arm">
  <kinegen base="base_footprint" tip="marker"/>
  <link name="world"/>
  <link name="base_footprint"/>
  <link name="base_link"/>
  <link name="torso_link"/>
  <link name="shoulder_pan_link"/>
  <link name="shoulder_lift_link"/>
  <link name="upperarm_roll_link"/>
  <link name="elbow_flex_link"/>
  <link name="forearm_roll_link"/>
  <link name="wrist_flex_link"/>
  <link name="wrist_roll_link"/>
  <link name="gripper_link"/>
  <link name="marker"/>
  <joint name="odometry" type="fixed">
    <parent link="world"/><child link="base_footprint"/>
    <origin xyz="1.2 -0.4 0" rpy="0 0 0.3"/>
  </joint>
  <joint name="base_mount" type="fixed">
    <parent link="base_footprint"/><child link="base_link"/>
    <origin xyz="0 0 0.12" rpy="0.004 -0.006 0"/>
  </joint>
  <joint name="torso_lift_joint" type="prismatic">
    <parent link="base_link"/><child link="torso_link"/>
    <origin xyz="-0.09 0 0.38" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.38" effort="450" velocity="0.1"/>
  </joint>
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="torso_link"/><child link="shoulder_pan_link"/>
    <origin xyz="0.12 0 0.35" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6" upper="1.6" effort="33" velocity="1.25"/>
  </joint>
  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_pan_link"/><child link="shoulder_lift_link"/>
    <origin xyz="0.12 0 0.06" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.2" upper="1.5" effort="130" velocity="1.45"/>
  </joint>
  <joint name="upperarm_roll_joint" type="continuous">
    <parent link="shoulder_lift_link"/><child link="upperarm_roll_link"/>
    <origin xyz="0.22 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
  </joint>
  <joint name="elbow_flex_joint" type="revolute">
    <parent link="upperarm_roll_link"/><child link="elbow_flex_link"/>
    <origin xyz="0.13 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.25" upper="2.25" effort="70" velocity="1.5"/>
  </joint>
  <joint name="forearm_roll_joint" type="continuous">
    <parent link="elbow_flex_link"/><child link="forearm_roll_link"/>
    <origin xyz="0.2 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
  </joint>
  <joint name="wrist_flex_joint" type="revolute">
    <parent link="forearm_roll_link"/><child link="wrist_flex_link"/>
    <origin xyz="0.12 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.15" upper="2.15" effort="20" velocity="2.3"/>
  </joint>
  <joint name="wrist_roll_joint" type="continuous">
    <parent link="wrist_flex_link"/><child link="wrist_roll_link"/>
    <origin xyz="0.14 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
  </joint>
  <joint name="gripper_axis" type="fixed">
    <parent link="wrist_roll_link"/><child link="gripper_link"/>
    <origin xyz="0.17 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="marker_mount" type="fixed">
    <parent link="gripper_link"/><child link="marker"/>
    <origin xyz="0 0 0.09" rpy="0 0 0"/>
  </joint>
</robot>
