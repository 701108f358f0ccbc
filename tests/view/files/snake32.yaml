# A 32-joint snake (the most joints a chain may have) for kinegen view's tests:
# alternating pitch and yaw joints, 0.1 m links, every fifth joint prismatic.
name: snake32
description: 32-joint snake (alternating axes, every fifth joint prismatic)
units: {length: m, angle: deg}
convention: standard_dh
joints:
  - {type: revolute, a: 0.1, d: 0, alpha: -90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 0.1, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 0.1, d: 0, alpha: -90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 0.1, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: prismatic, a: 0, d: 0.05, alpha: -90, theta: 0, limits: [0, 0.1]}
  - {type: revolute, a: 0.1, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 0.1, d: 0, alpha: -90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 0.1, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 0.1, d: 0, alpha: -90, theta: 0, limits: [-90, 90]}
  - {type: prismatic, a: 0, d: 0.05, alpha: 90, theta: 0, limits: [0, 0.1]}
  - {type: revolute, a: 0.1, d: 0, alpha: -90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 0.1, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 0.1, d: 0, alpha: -90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 0.1, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: prismatic, a: 0, d: 0.05, alpha: -90, theta: 0, limits: [0, 0.1]}
  - {type: revolute, a: 0.1, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 0.1, d: 0, alpha: -90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 0.1, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 0.1, d: 0, alpha: -90, theta: 0, limits: [-90, 90]}
  - {type: prismatic, a: 0, d: 0.05, alpha: 90, theta: 0, limits: [0, 0.1]}
  - {type: revolute, a: 0.1, d: 0, alpha: -90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 0.1, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 0.1, d: 0, alpha: -90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 0.1, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: prismatic, a: 0, d: 0.05, alpha: -90, theta: 0, limits: [0, 0.1]}
  - {type: revolute, a: 0.1, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 0.1, d: 0, alpha: -90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 0.1, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 0.1, d: 0, alpha: -90, theta: 0, limits: [-90, 90]}
  - {type: prismatic, a: 0, d: 0.05, alpha: 90, theta: 0, limits: [0, 0.1]}
  - {type: revolute, a: 0.1, d: 0, alpha: -90, theta: 0, limits: [-90, 90]}
  - {type: revolute, a: 0.1, d: 0, alpha: 90, theta: 0, limits: [-90, 90]}
