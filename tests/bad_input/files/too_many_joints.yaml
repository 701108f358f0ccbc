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
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 10, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
