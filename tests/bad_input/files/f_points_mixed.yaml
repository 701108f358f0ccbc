delimiter: ";"
decimal: ","
joints: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
position: [x, y, z]
positions: [[x, y, z], [qx, qy, qz]]
position_unit: mm
