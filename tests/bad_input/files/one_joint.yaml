name: one
units: {length: mm, angle: deg}
convention: standard_dh
joints:
  - {name: j1, type: revolute, a: 100, d: 0, alpha: 0, theta: 0, limits: [-90, 90]}
