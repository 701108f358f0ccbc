# A calibrated TA-40 with joint terms (compliance, sine and cosine on most joints, as
# `kinegen calibrate --terms all` writes them), for the generated code with joint terms
# (tests/generator/test_generated_joint_terms.cpp). Errors as in tests/robots/ta40_calibrated.yaml.
# TA-40 subsea hydraulic manipulator (Petrobras ROV arm), Table 1 of the seed
# (../shared/reference/ta40-chapter.txt, section 4.3.7). Table 1 is the source of
# truth: the prose's alpha1 = -90 is a typo. The tool point is the origin of
# frame 6, 360 mm along the joint-6 axis.
name: ta40_terms
description: TA-40 hydraulic manipulator, 6R, spherical wrist (seed Table 1)
units: {length: mm, angle: deg}
convention: standard_dh
joints:
  # Joint 1 limits are from the seed (section 4.5: -10 to 90 deg).
  - {name: shoulder_yaw, type: revolute, a: 115, d: 0, alpha: 90, theta: 0, limits: [-10, 90]}
  # ASSUMPTION: the seed gives no limits for joints 2-6; these are plausible
  # ranges for the arm (elbow-up working envelope, wrist nearly a full turn).
  - {name: shoulder_pitch, type: revolute, a: 753, d: 0, alpha: 0, theta: 0, limits: [-90, 90]}
  - {name: elbow, type: revolute, a: 188, d: 0, alpha: 90, theta: 0, limits: [-150, 150]}
  - {name: forearm_roll, type: revolute, a: 0, d: 747, alpha: -90, theta: 0, limits: [-180, 180]}
  - {name: wrist_pitch, type: revolute, a: 0, d: 0, alpha: 90, theta: 0, limits: [-120, 120]}
  - {name: wrist_roll, type: revolute, a: 0, d: 360, alpha: 0, theta: 0, limits: [-180, 180]}

# Calibrated by kinegen: simulated TRUE errors (seed 3); hidden from calibration
# Identified error parameters (translations in mm, rotations in deg).
errors:
  eps_x0: -1.4690536441114193
  eps_y0: 0.2837610329366642
  eps_z0: -1.8945183168808963
  eps_p0: 0.15434395900356884
  eps_r0: -0.3014145778672319
  eps_s0: 0.12994683532649048
  eps_x1: -0.5589157695845814
  eps_y1: 1.7144386768882003
  eps_z1: -0.9113562007054596
  eps_p1: 0.07750926193137125
  eps_r1: 0.032862197854180965
  eps_s1: -0.13945234570165532
  eps_x2: 0.8993098872832546
  eps_y2: 0.148306739293157
  eps_z2: 0.9843569950968245
  eps_p2: -0.10055765052321937
  eps_r2: -0.0008484283682543278
  eps_s2: 0.06301631768482792
  eps_x3: -1.3822141964349806
  eps_y3: -0.5777583913485724
  eps_z3: -0.6330560517311173
  eps_p3: 0.11271943558177629
  eps_r3: -0.19000327416426002
  eps_s3: -0.21185144875317322
  eps_x4: 0.6484996485291352
  eps_y4: 2.2251130597188804
  eps_z4: 0.09090033933750483
  eps_p4: -0.04458031258719235
  eps_r4: -0.04449491781348232
  eps_s4: -0.24245250437509475
  eps_x5: 0.8878919591335281
  eps_y5: 0.31890306409493024
  eps_z5: -0.4215352275961416
  eps_p5: 0.03497154029085808
  eps_r5: -0.023011273915442713
  eps_s5: 0.13658482751543252
  eps_x6: 0.08341871529131961
  eps_y6: 0.2842712851699116
  eps_z6: 1.3968140522550612
  eps_p6: 0.20176302876025642
  eps_r6: 0.21227893170565232
  eps_s6: -0.2706357231408662
joint_terms:
  compliance: [1e-7, 2e-7, 4e-7, 2e-7, 2e-7, 1e-7]
  sine: [3e-4, -2e-4, 0, 1e-4, 0, 2e-4]
  cosine: [0, 1e-4, -3e-4, 0, 2e-4, 0]
