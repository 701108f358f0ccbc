# The IPA UR10 dataset's export (../shared/data/realdata/ipa_ur10_landgraf): ';'-separated,
# decimal commas, the UR joint names, the T-Mac position in the tracker frame in mm.
delimiter: ";"
decimal: ","
joints: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
position: [measurement_x, measurement_y, measurement_z]
position_unit: mm
