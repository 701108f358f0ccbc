# The IPA UR10 dataset's export with the T-Mac's orientation (6-D): as
# ipa_ur10_position.yaml, plus the probe's rotation as intrinsic XYZ Euler
# angles in degrees (the other sequences leave residuals of hundreds of mm).
delimiter: ";"
decimal: ","
joints: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
position: [measurement_x, measurement_y, measurement_z]
position_unit: mm
orientation: {type: euler, columns: [measurement_rx, measurement_ry, measurement_rz], sequence: XYZ, unit: deg}
