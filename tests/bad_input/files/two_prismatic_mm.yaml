name: two_p
units: {length: mm, angle: deg}
convention: standard_dh
joints:
  - {name: j1, type: revolute, a: 100, d: 0, alpha: 0, theta: 0, limits: [-90, 90]}
  - {name: j2, type: prismatic, a: 0, d: 1000, alpha: 0, theta: 0, limits: [0, 500]}
