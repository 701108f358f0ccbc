<?xml version="1.0"?>
<!-- A mobile manipulator written for kinegen's tests (not any maker's file): the joint layout of a TIAGo-like robot (floating odometry base, prismatic torso lift, 7-joint arm, 2-joint pan-tilt head with an RGB camera, a gripper with a mimic finger holding a checkerboard). Dimensions are our own. Lengths in metres. -->
<robot name="mobile_manipulator">
  <link name="odom"/>
  <link name="base_footprint"/>
  <link name="base_link"><visual><geometry><box size="0.5 0.5 0.3"/></geometry></visual></link>
  <link name="torso_fixed_link"/>
  <link name="torso_lift_link"><visual><geometry><box size="0.3 0.3 0.2"/></geometry></visual></link>
  <link name="head_1_link"/>
  <link name="head_2_link"><visual><geometry><box size="0.12 0.2 0.1"/></geometry></visual></link>
  <link name="camera_link"/>
  <link name="camera_optical_frame"/>
  <link name="right_arm_1_link"/>
  <link name="right_arm_2_link"/>
  <link name="right_arm_3_link"/>
  <link name="right_arm_4_link"/>
  <link name="right_arm_5_link"/>
  <link name="right_arm_6_link"/>
  <link name="right_arm_7_link"/>
  <link name="right_tool_link"/>
  <link name="right_gripper_link"><visual><geometry><box size="0.05 0.1 0.06"/></geometry></visual></link>
  <link name="right_left_finger"/>
  <link name="right_right_finger"/>
  <link name="right_board"/>
  <joint name="odom_joint" type="floating">
    <parent link="odom"/><child link="base_footprint"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="base_footprint_joint" type="fixed">
    <parent link="base_footprint"/><child link="base_link"/>
    <origin xyz="0 0 0.0985" rpy="0 0 0"/>
  </joint>
  <joint name="torso_fixed_joint" type="fixed">
    <parent link="base_link"/><child link="torso_fixed_link"/>
    <origin xyz="-0.062 0 0.193" rpy="0 0 0"/>
  </joint>
  <joint name="torso_lift_joint" type="prismatic">
    <parent link="torso_fixed_link"/><child link="torso_lift_link"/>
    <origin xyz="0 0 0.597" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.35" effort="50" velocity="2"/>
  </joint>
  <joint name="head_1_joint" type="revolute">
    <parent link="torso_lift_link"/><child link="head_1_link"/>
    <origin xyz="0.182 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.25" upper="1.25" effort="50" velocity="2"/>
  </joint>
  <joint name="head_2_joint" type="revolute">
    <parent link="head_1_link"/><child link="head_2_link"/>
    <origin xyz="0.005 0 0.098" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.95" upper="0.75" effort="50" velocity="2"/>
  </joint>
  <joint name="camera_joint" type="fixed">
    <parent link="head_2_link"/><child link="camera_link"/>
    <origin xyz="0.07 0.02 0.09" rpy="0 0 0"/>
  </joint>
  <joint name="camera_optical_joint" type="fixed">
    <parent link="camera_link"/><child link="camera_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.5708 0 -1.5708"/>
  </joint>
  <joint name="right_arm_1_joint" type="revolute">
    <parent link="torso_lift_link"/><child link="right_arm_1_link"/>
    <origin xyz="0.155 -0.014 -0.151" rpy="0 0 -1.5708"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.4" upper="2.4" effort="50" velocity="2"/>
  </joint>
  <joint name="right_arm_2_joint" type="revolute">
    <parent link="right_arm_1_link"/><child link="right_arm_2_link"/>
    <origin xyz="0.12 -0.02 -0.03" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.1" effort="50" velocity="2"/>
  </joint>
  <joint name="right_arm_3_joint" type="revolute">
    <parent link="right_arm_2_link"/><child link="right_arm_3_link"/>
    <origin xyz="0.09 0 -0.002" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.4" upper="1.5" effort="50" velocity="2"/>
  </joint>
  <joint name="right_arm_4_joint" type="revolute">
    <parent link="right_arm_3_link"/><child link="right_arm_4_link"/>
    <origin xyz="0.22 0 0.01" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.3" upper="2.3" effort="50" velocity="2"/>
  </joint>
  <joint name="right_arm_5_joint" type="revolute">
    <parent link="right_arm_4_link"/><child link="right_arm_5_link"/>
    <origin xyz="0.16 -0.02 0.027" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" effort="50" velocity="2"/>
  </joint>
  <joint name="right_arm_6_joint" type="revolute">
    <parent link="right_arm_5_link"/><child link="right_arm_6_link"/>
    <origin xyz="0.15 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.4" upper="1.4" effort="50" velocity="2"/>
  </joint>
  <joint name="right_arm_7_joint" type="revolute">
    <parent link="right_arm_6_link"/><child link="right_arm_7_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" effort="50" velocity="2"/>
  </joint>
  <joint name="right_tool_joint" type="fixed">
    <parent link="right_arm_7_link"/><child link="right_tool_link"/>
    <origin xyz="0.057 0 0" rpy="1.5708 0 0"/>
  </joint>
  <joint name="right_gripper_joint" type="fixed">
    <parent link="right_tool_link"/><child link="right_gripper_link"/>
    <origin xyz="0.01 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="right_left_finger_joint" type="prismatic">
    <parent link="right_gripper_link"/><child link="right_left_finger"/>
    <origin xyz="0.09 0.02 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.045" effort="50" velocity="2"/>
  </joint>
  <joint name="right_right_finger_joint" type="prismatic">
    <parent link="right_gripper_link"/><child link="right_right_finger"/>
    <origin xyz="0.09 -0.02 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.045" effort="50" velocity="2"/>
    <mimic joint="right_left_finger_joint"/>
  </joint>
  <joint name="right_board_joint" type="fixed">
    <parent link="right_gripper_link"/><child link="right_board"/>
    <origin xyz="0.13 0 0" rpy="0 1.5708 0"/>
  </joint>
</robot>
