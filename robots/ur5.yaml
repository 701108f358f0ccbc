# Universal Robots UR5, standard DH from the manufacturer's published
# parameters (metres). Every joint turns +-360 degrees.
name: ur5
description: Universal Robots UR5 (published DH parameters)
units: {length: m, angle: deg}
convention: standard_dh
joints:
  - {type: revolute, a: 0,        d: 0.089159, alpha: 90,  theta: 0, limits: [-360, 360]}
  - {type: revolute, a: -0.425,   d: 0,        alpha: 0,   theta: 0, limits: [-360, 360]}
  - {type: revolute, a: -0.39225, d: 0,        alpha: 0,   theta: 0, limits: [-360, 360]}
  - {type: revolute, a: 0,        d: 0.10915,  alpha: 90,  theta: 0, limits: [-360, 360]}
  - {type: revolute, a: 0,        d: 0.09465,  alpha: -90, theta: 0, limits: [-360, 360]}
  - {type: revolute, a: 0,        d: 0.0823,   alpha: 0,   theta: 0, limits: [-360, 360]}
