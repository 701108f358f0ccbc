# TA-40 subsea hydraulic manipulator (Petrobras ROV arm), Table 1 of the seed
# (../shared/reference/ta40-chapter.txt, section 4.3.7). Table 1 is the source of
# truth: the prose's alpha1 = -90 is a typo. The tool point is the origin of
# frame 6, 360 mm along the joint-6 axis.
name: ta40
description: TA-40 hydraulic manipulator, 6R, spherical wrist (seed Table 1)
units: {length: mm, angle: deg}
convention: standard_dh
# The seed's rule (section 4.5): of the IK solutions inside the limits, the one
# with the elbow above the shoulder-wrist line, then the nearest to the current
# configuration.
ik: {prefer: [elbow_up]}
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

# Calibrated by kinegen: simulated TRUE errors (seed 1); hidden from calibration
# Identified error parameters (translations in mm, rotations in deg).
errors:
  eps_x0: -0.41835855019315477
  eps_y0: -0.04261105322961897
  eps_z0: 0.7427997657724406
  eps_p0: -0.037342176950271755
  eps_r0: -0.1192719365564238
  eps_s0: -0.008197027848205744
  eps_x1: 2.0958888201358
  eps_y1: 1.082530054143699
  eps_z1: 0.12709697871595196
  eps_p1: -0.12882181557843075
  eps_r1: -0.09724316122154422
  eps_s1: 0.10118563395555465
  eps_x2: -1.6482758436082015
  eps_y2: -0.5357508826290068
  eps_z2: 0.9882385613719257
  eps_p2: -0.09407866294664624
  eps_r2: -0.26169308425029353
  eps_s2: -0.02889946544241152
  eps_x3: 1.0640770900421206
  eps_y3: -0.9143631789641856
  eps_z3: -2.0332766427688584
  eps_p3: -0.06093082423903424
  eps_r3: -0.10911151323133306
  eps_s3: -0.050276191880703106
  eps_x4: 1.1059688947848243
  eps_y4: 1.4574038338014277
  eps_z4: -0.5203097718260146
  eps_p4: 0.19485907162141752
  eps_r4: -0.35846863226420544
  eps_s4: 0.10559520375697555
  eps_x5: 0.4251476597991952
  eps_y5: -1.357283554987966
  eps_z5: -0.30565074699347716
  eps_p5: 0.12725537832112818
  eps_r5: -0.04956699924222407
  eps_s5: 0.08016948548785034
  eps_x6: -0.4263171477823096
  eps_y6: 0.018175894809794015
  eps_z6: 0.0984463740937453
  eps_p6: 0.00018303747353486018
  eps_r6: 0.10038364313610974
  eps_s6: 0.025357074042709538
registration:
  eps_x0: 0.1
