delimiter: ";"
decimal: ","
joints: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
positions:
  - [x, y, z]
  - [qx, qy]
position_unit: mm
