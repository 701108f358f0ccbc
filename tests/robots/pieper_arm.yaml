# A 6R arm with a spherical wrist but no planar elbow: joint 3's axis is tilted
# 30 deg from joint 2's, and joint 2's 20 deg from perpendicular to joint 1's, so
# joint 1 cannot be solved first and the generated ik() takes Pieper's general
# reduction (a quartic in tan(x/2)). Keeps that path of the generator tested.
name: pieper_arm
description: 6R test arm, spherical wrist, skewed shoulder and elbow (Pieper's general case)
units: {length: m, angle: deg}
convention: standard_dh
joints:
  - {type: revolute, a: 0.12, d: 0.40, alpha: 70,  theta: 0,  limits: [-170, 170]}
  - {type: revolute, a: 0.50, d: 0.06, alpha: 30,  theta: 10, limits: [-120, 120]}
  - {type: revolute, a: 0.10, d: 0.03, alpha: 90,  theta: 0,  limits: [-150, 150]}
  - {type: revolute, a: 0,    d: 0.45, alpha: -90, theta: 0,  limits: [-180, 180]}
  - {type: revolute, a: 0,    d: 0,    alpha: 90,  theta: 0,  limits: [-120, 120]}
  - {type: revolute, a: 0,    d: 0.10, alpha: 0,   theta: 0,  limits: [-180, 180]}
