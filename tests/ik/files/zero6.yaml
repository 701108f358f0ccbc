name: zero6
description: Test arm, six revolute joints meeting in one point (every link of zero length), so every target has a 3-dimensional family of solutions
units: {length: m, angle: rad}
convention: standard_dh
joints:
  - {type: revolute, a: 0, d: 0, alpha: 1.5707963267948966, theta: 0, limits: [-3, 3]}
  - {type: revolute, a: 0, d: 0, alpha: -1.5707963267948966, theta: 0, limits: [-3, 3]}
  - {type: revolute, a: 0, d: 0, alpha: 1.5707963267948966, theta: 0, limits: [-3, 3]}
  - {type: revolute, a: 0, d: 0, alpha: -1.5707963267948966, theta: 0, limits: [-3, 3]}
  - {type: revolute, a: 0, d: 0, alpha: 1.5707963267948966, theta: 0, limits: [-3, 3]}
  - {type: revolute, a: 0, d: 0, alpha: 0, theta: 0, limits: [-3, 3]}
