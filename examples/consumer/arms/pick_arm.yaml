# A 5-axis pick-and-place arm of this project (not one of kinegen's robots).
name: pick_arm
description: 5-axis pick arm, a consumer project's own robot file
units: {length: mm, angle: deg}
convention: standard_dh
tool: {xyz: [0, 0, 95]}
joints:
  - {name: base, type: revolute, a: 40, d: 310, alpha: 90, theta: 0, limits: [-170, 170]}
  - {name: shoulder, type: revolute, a: 350, d: 0, alpha: 0, theta: 90, limits: [-90, 135]}
  - {name: elbow, type: revolute, a: 25, d: 0, alpha: 90, theta: 0, limits: [-120, 150]}
  - {name: wrist_roll, type: revolute, a: 0, d: 330, alpha: -90, theta: 0, limits: [-190, 190]}
  - {name: wrist_pitch, type: revolute, a: 0, d: 0, alpha: 0, theta: 0, limits: [-120, 120]}
