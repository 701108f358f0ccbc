<?xml version="1.0"?>
<!-- A dual-arm torso written for kinegen's tests (not any maker's file): the joint layout of a Baxter- or YuMi-like robot: a waist that turns the torso, two 6-joint arms (shoulder yaw, pitch, elbow pitch, wrist roll, pitch, roll) mounted tilted on the torso sides, each with a tool flange and a board, and a fixed chest camera. Dimensions are our own. Lengths in metres. -->
<robot name="dual_arm_torso">
  <link name="base_link"><visual><geometry><box size="0.4 0.4 0.8"/></geometry></visual></link>
  <link name="torso_link"><visual><geometry><box size="0.3 0.4 0.4"/></geometry></visual></link>
  <link name="chest_camera_link"/>
  <link name="chest_camera_optical"/>
  <link name="left_link_1"/>
  <link name="left_link_2"/>
  <link name="left_link_3"/>
  <link name="left_link_4"/>
  <link name="left_link_5"/>
  <link name="left_link_6"/>
  <link name="left_flange"/>
  <link name="left_tool"/>
  <link name="left_board"/>
  <link name="right_link_1"/>
  <link name="right_link_2"/>
  <link name="right_link_3"/>
  <link name="right_link_4"/>
  <link name="right_link_5"/>
  <link name="right_link_6"/>
  <link name="right_flange"/>
  <link name="right_tool"/>
  <link name="right_board"/>
  <joint name="waist_joint" type="revolute">
    <parent link="base_link"/><child link="torso_link"/>
    <origin xyz="0 0 0.9" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.6" upper="1.6" effort="50" velocity="2"/>
  </joint>
  <joint name="chest_camera_joint" type="fixed">
    <parent link="torso_link"/><child link="chest_camera_link"/>
    <origin xyz="0.12 0 0.25" rpy="0 0.5 0"/>
  </joint>
  <joint name="chest_camera_optical_joint" type="fixed">
    <parent link="chest_camera_link"/><child link="chest_camera_optical"/>
    <origin xyz="0 0 0" rpy="-1.5708 0 -1.5708"/>
  </joint>
  <joint name="left_joint_1" type="revolute">
    <parent link="torso_link"/><child link="left_link_1"/>
    <origin xyz="0.05 0.2 0.3" rpy="-0.6 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="50" velocity="2"/>
  </joint>
  <joint name="left_joint_2" type="revolute">
    <parent link="left_link_1"/><child link="left_link_2"/>
    <origin xyz="0 0 0.11" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="1.8" effort="50" velocity="2"/>
  </joint>
  <joint name="left_joint_3" type="revolute">
    <parent link="left_link_2"/><child link="left_link_3"/>
    <origin xyz="0.03 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="50" velocity="2"/>
  </joint>
  <joint name="left_joint_4" type="revolute">
    <parent link="left_link_3"/><child link="left_link_4"/>
    <origin xyz="0.25 0 0.02" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="50" velocity="2"/>
  </joint>
  <joint name="left_joint_5" type="revolute">
    <parent link="left_link_4"/><child link="left_link_5"/>
    <origin xyz="0.04 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="50" velocity="2"/>
  </joint>
  <joint name="left_joint_6" type="revolute">
    <parent link="left_link_5"/><child link="left_link_6"/>
    <origin xyz="0.03 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="50" velocity="2"/>
  </joint>
  <joint name="left_flange_joint" type="fixed">
    <parent link="left_link_6"/><child link="left_flange"/>
    <origin xyz="0.04 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="left_tool_joint" type="fixed">
    <parent link="left_flange"/><child link="left_tool"/>
    <origin xyz="0.11 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="left_board_joint" type="fixed">
    <parent link="left_flange"/><child link="left_board"/>
    <origin xyz="0.06 0 0" rpy="0 -1.5708 0"/>
  </joint>
  <joint name="right_joint_1" type="revolute">
    <parent link="torso_link"/><child link="right_link_1"/>
    <origin xyz="0.05 -0.2 0.3" rpy="0.6 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.9" upper="2.9" effort="50" velocity="2"/>
  </joint>
  <joint name="right_joint_2" type="revolute">
    <parent link="right_link_1"/><child link="right_link_2"/>
    <origin xyz="0 0 0.11" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="1.8" effort="50" velocity="2"/>
  </joint>
  <joint name="right_joint_3" type="revolute">
    <parent link="right_link_2"/><child link="right_link_3"/>
    <origin xyz="0.03 0 0.3" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2.6" upper="2.6" effort="50" velocity="2"/>
  </joint>
  <joint name="right_joint_4" type="revolute">
    <parent link="right_link_3"/><child link="right_link_4"/>
    <origin xyz="0.25 0 0.02" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="50" velocity="2"/>
  </joint>
  <joint name="right_joint_5" type="revolute">
    <parent link="right_link_4"/><child link="right_link_5"/>
    <origin xyz="0.04 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="50" velocity="2"/>
  </joint>
  <joint name="right_joint_6" type="revolute">
    <parent link="right_link_5"/><child link="right_link_6"/>
    <origin xyz="0.03 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3" upper="3" effort="50" velocity="2"/>
  </joint>
  <joint name="right_flange_joint" type="fixed">
    <parent link="right_link_6"/><child link="right_flange"/>
    <origin xyz="0.04 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="right_tool_joint" type="fixed">
    <parent link="right_flange"/><child link="right_tool"/>
    <origin xyz="0.11 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="right_board_joint" type="fixed">
    <parent link="right_flange"/><child link="right_board"/>
    <origin xyz="0.06 0 0" rpy="0 -1.5708 0"/>
  </joint>
</robot>
