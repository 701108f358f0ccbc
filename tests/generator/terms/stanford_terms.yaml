# The Stanford arm (robots/stanford.yaml) with joint terms: a prismatic joint's compliance
# (the axial load) and a joint whose angle offset (10 deg) is not a multiple of 90 degrees,
# so sin(q) and cos(q) of the harmonics come from sin(q + 10 deg) and cos(q + 10 deg).
name: stanford_terms
description: Stanford arm with joint terms
units: {length: m, angle: deg}
convention: standard_dh
joints:
  - {type: revolute,  a: 0, d: 0.412, alpha: -90, theta: 0,   limits: [-170, 170]}
  - {type: revolute,  a: 0, d: 0.154, alpha: 90,  theta: 0,   limits: [-170, 170]}
  - {type: prismatic, a: 0, d: 0,     alpha: 0,   theta: -90, limits: [0.3048, 1.27]}
  - {type: revolute,  a: 0, d: 0,     alpha: -90, theta: 10,  limits: [-170, 170]}
  - {type: revolute,  a: 0, d: 0,     alpha: 90,  theta: 0,   limits: [-90, 90]}
  - {type: revolute,  a: 0, d: 0.263, alpha: 0,   theta: 0,   limits: [-170, 170]}
joint_terms:
  compliance: [0, 2e-3, 1e-4, 1e-3, 1e-3, 0]
  sine: [3e-4, -2e-4, 0, 4e-4, 0, 1e-4]
  cosine: [1e-4, 0, 0, -2e-4, 3e-4, 0]
