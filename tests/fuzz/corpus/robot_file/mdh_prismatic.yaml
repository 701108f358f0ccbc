# A modified-DH (Craig) arm with two prismatic joints, a gantry-like PRPRR.
name: mdh_prismatic
description: Test arm, PRPRR in modified DH with prismatic offsets
units: {length: m, angle: deg}
convention: modified_dh
tool: {xyz: [0.02, 0, 0.15], rpy: [90, 0, -20]}
joints:
  - {type: prismatic, a: 0,    d: 0.2,  alpha: 0,   theta: 15,  limits: [0, 1.5]}
  - {type: revolute,  a: 0.1,  d: 0.05, alpha: -90, theta: 0,   limits: [-170, 170]}
  - {type: prismatic, a: 0.3,  d: 0.1,  alpha: 90,  theta: -90, limits: [-0.4, 0.4]}
  - {type: revolute,  a: 0,    d: 0.25, alpha: 37,  theta: 5,   limits: [-120, 120]}
  - {type: revolute,  a: 0.05, d: 0,    alpha: -90, theta: 0,   limits: [-180, 180]}
