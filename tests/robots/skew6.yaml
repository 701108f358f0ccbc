# A 6R arm with no special geometry: every a, d and alpha non-zero and odd, in
# radians and metres, as someone else might write it.
name: skew6
description: Test arm, 6R with generic geometry (radians)
units: {length: m, angle: rad}
convention: standard_dh
base: {xyz: [0.01, 0.02, 0.5], rpy: [0.1, -0.2, 0.3]}
joints:
  - {type: revolute, a: 0.05,  d: 0.31,  alpha: 1.3,   theta: 0.2,  limits: [-3.0, 3.0]}
  - {type: revolute, a: 0.42,  d: 0.07,  alpha: -0.15, theta: -1.0, limits: [-2.0, 2.5]}
  - {type: revolute, a: 0.03,  d: -0.11, alpha: 1.62,  theta: 0.4,  limits: [-2.8, 2.8]}
  - {type: revolute, a: 0.012, d: 0.38,  alpha: -1.49, theta: 0,    limits: [-3.1, 3.1]}
  - {type: revolute, a: 0.02,  d: 0.015, alpha: 1.7,   theta: 3.0,  limits: [-2.0, 2.0]}
  - {type: revolute, a: 0.001, d: 0.09,  alpha: 0.25,  theta: -0.3, limits: [-3.1, 3.1]}
