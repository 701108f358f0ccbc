name: coincident12
description: Test arm, a 6R arm whose first two joint axes coincide (joint 2 adds nothing joint 1 cannot), so a 1-dimensional family of solutions
units: {length: m, angle: rad}
convention: standard_dh
joints:
  - {type: revolute, a: 0, d: 0.2, alpha: 0, theta: 0, limits: [-3, 3]}
  - {type: revolute, a: 0, d: 0.1, alpha: 1.5707963267948966, theta: 0, limits: [-3, 3]}
  - {type: revolute, a: 0.4, d: 0, alpha: 0, theta: 0, limits: [-3, 3]}
  - {type: revolute, a: 0.05, d: 0.35, alpha: 1.5707963267948966, theta: 0, limits: [-3, 3]}
  - {type: revolute, a: 0, d: 0, alpha: -1.5707963267948966, theta: 0, limits: [-3, 3]}
  - {type: revolute, a: 0, d: 0.08, alpha: 0, theta: 0, limits: [-3, 3]}
