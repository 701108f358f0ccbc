<?xml version="1.0"?>
<!-- A humanoid upper body written for kinegen's tests (not any maker's file): the joint layout of a TALOS- or REEM-C-like robot: a pelvis, a waist (yaw, pitch), a neck (yaw, pitch) with a head camera, two 7-joint arms with grippers holding boards. Dimensions are our own. Lengths in metres. -->
<robot name="humanoid_torso">
  <link name="pelvis"><visual><geometry><box size="0.3 0.3 0.2"/></geometry></visual></link>
  <link name="waist_link"/>
  <link name="chest_link"><visual><geometry><box size="0.3 0.4 0.4"/></geometry></visual></link>
  <link name="head_1_link"/>
  <link name="head_2_link"><visual><geometry><box size="0.12 0.2 0.1"/></geometry></visual></link>
  <link name="camera_link"/>
  <link name="camera_optical_frame"/>
  <link name="left_arm_1_link"/>
  <link name="left_arm_2_link"/>
  <link name="left_arm_3_link"/>
  <link name="left_arm_4_link"/>
  <link name="left_arm_5_link"/>
  <link name="left_arm_6_link"/>
  <link name="left_arm_7_link"/>
  <link name="left_tool_link"/>
  <link name="left_gripper_link"><visual><geometry><box size="0.05 0.1 0.06"/></geometry></visual></link>
  <link name="left_left_finger"/>
  <link name="left_right_finger"/>
  <link name="left_board"/>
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
  <joint name="waist_yaw_joint" type="revolute">
    <parent link="pelvis"/><child link="waist_link"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.2" upper="1.2" effort="50" velocity="2"/>
  </joint>
  <joint name="waist_pitch_joint" type="revolute">
    <parent link="waist_link"/><child link="chest_link"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.2" upper="0.9" effort="50" velocity="2"/>
  </joint>
  <joint name="head_1_joint" type="revolute">
    <parent link="chest_link"/><child link="head_1_link"/>
    <origin xyz="0 0 0.32" rpy="0 0 0"/>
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
  <joint name="left_arm_1_joint" type="revolute">
    <parent link="chest_link"/><child link="left_arm_1_link"/>
    <origin xyz="0 0.23 0.2" rpy="0 0 -1.5708"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.4" upper="2.4" effort="50" velocity="2"/>
  </joint>
  <joint name="left_arm_2_joint" type="revolute">
    <parent link="left_arm_1_link"/><child link="left_arm_2_link"/>
    <origin xyz="0.12 0.02 -0.03" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="1.1" effort="50" velocity="2"/>
  </joint>
  <joint name="left_arm_3_joint" type="revolute">
    <parent link="left_arm_2_link"/><child link="left_arm_3_link"/>
    <origin xyz="0.09 0 -0.002" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.4" upper="1.5" effort="50" velocity="2"/>
  </joint>
  <joint name="left_arm_4_joint" type="revolute">
    <parent link="left_arm_3_link"/><child link="left_arm_4_link"/>
    <origin xyz="0.22 0 0.01" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.3" upper="2.3" effort="50" velocity="2"/>
  </joint>
  <joint name="left_arm_5_joint" type="revolute">
    <parent link="left_arm_4_link"/><child link="left_arm_5_link"/>
    <origin xyz="0.16 0.02 0.027" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" effort="50" velocity="2"/>
  </joint>
  <joint name="left_arm_6_joint" type="revolute">
    <parent link="left_arm_5_link"/><child link="left_arm_6_link"/>
    <origin xyz="0.15 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.4" upper="1.4" effort="50" velocity="2"/>
  </joint>
  <joint name="left_arm_7_joint" type="revolute">
    <parent link="left_arm_6_link"/><child link="left_arm_7_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-2" upper="2" effort="50" velocity="2"/>
  </joint>
  <joint name="left_tool_joint" type="fixed">
    <parent link="left_arm_7_link"/><child link="left_tool_link"/>
    <origin xyz="0.057 0 0" rpy="1.5708 0 0"/>
  </joint>
  <joint name="left_gripper_joint" type="fixed">
    <parent link="left_tool_link"/><child link="left_gripper_link"/>
    <origin xyz="0.01 0 0" rpy="0 0 0"/>
  </joint>
  <joint name="left_left_finger_joint" type="prismatic">
    <parent link="left_gripper_link"/><child link="left_left_finger"/>
    <origin xyz="0.09 0.02 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.045" effort="50" velocity="2"/>
  </joint>
  <joint name="left_right_finger_joint" type="prismatic">
    <parent link="left_gripper_link"/><child link="left_right_finger"/>
    <origin xyz="0.09 -0.02 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.045" effort="50" velocity="2"/>
    <mimic joint="left_left_finger_joint"/>
  </joint>
  <joint name="left_board_joint" type="fixed">
    <parent link="left_gripper_link"/><child link="left_board"/>
    <origin xyz="0.13 0 0" rpy="0 1.5708 0"/>
  </joint>
  <joint name="right_arm_1_joint" type="revolute">
    <parent link="chest_link"/><child link="right_arm_1_link"/>
    <origin xyz="0 -0.23 0.2" rpy="0 0 1.5708"/>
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
