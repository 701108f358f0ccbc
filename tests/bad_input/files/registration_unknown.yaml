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
errors:
  eps_x1: 0.1
registration:
  eps_q9: 0.1
