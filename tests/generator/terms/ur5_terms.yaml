# A UR5 (robots/ur5.yaml) with joint terms and no geometric errors: its generated ik() is the
# parallel-axes closed form, then the terms (tests/generator/test_generated_joint_terms.cpp).
name: ur5_terms
description: Universal Robots UR5 with joint terms
units: {length: m, angle: deg}
convention: standard_dh
joints:
  - {type: revolute, a: 0,        d: 0.089159, alpha: 90,  theta: 0, limits: [-360, 360]}
  - {type: revolute, a: -0.425,   d: 0,        alpha: 0,   theta: 0, limits: [-360, 360]}
  - {type: revolute, a: -0.39225, d: 0,        alpha: 0,   theta: 0, limits: [-360, 360]}
  - {type: revolute, a: 0,        d: 0.10915,  alpha: 90,  theta: 0, limits: [-360, 360]}
  - {type: revolute, a: 0,        d: 0.09465,  alpha: -90, theta: 0, limits: [-360, 360]}
  - {type: revolute, a: 0,        d: 0.0823,   alpha: 0,   theta: 0, limits: [-360, 360]}
joint_terms:
  compliance: [0, 1e-3, 2e-3, 1e-3, 0, 0]
  sine: [5e-4, 0, -3e-4, 0, 2e-4, 0]
  cosine: [0, 4e-4, 0, -2e-4, 0, 1e-4]
