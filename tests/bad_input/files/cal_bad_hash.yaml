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

# Calibrated by kinegen: 30 simulated tracker measurements of the TA-40 (test fixture)
# The nominal arm these errors were identified on (kinegen refuses them for another).
nominal_hash: not-a-hash
# Identified error parameters (translations in mm, rotations in deg).
errors:
  eps_x0: -0.4180004501043271
  eps_y0: -0.045242599442067336
  eps_p0: -0.03717498732356355
  eps_s0: -0.00812556140668003
  eps_x1: 2.099492591258066
  eps_y1: 1.815427661590555
  eps_p1: -0.12901258754000935
  eps_s1: -0.018167941448265033
  eps_x2: -1.6510182872158168
  eps_y2: -1.8095173257257686
  eps_p2: -0.09404971859433175
  eps_s2: -0.028285183418902394
  eps_x3: 1.0545668110994793
  eps_y3: 0.440592399680706
  eps_p3: -0.061140337519217464
  eps_s3: -0.4086460686757021
  eps_x4: 1.1059160952557
  eps_y4: 2.3020314262604087
  eps_p4: 0.19485867401056212
  eps_s4: 0.21461562755496588
  eps_x5: -1.3211530544523062
  eps_y5: -2.6790569897865106
  eps_x6: -0.4276786235447664
  eps_y6: 0.021135604665034665
  eps_z6: -0.21199452489245227
