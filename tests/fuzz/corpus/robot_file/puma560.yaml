# Unimation Puma 560, standard DH as in Corke's Robotics Toolbox (mdl_puma560),
# metres, no pedestal (frame 0 at the shoulder). Limits are the toolbox's qlim.
name: puma560
description: Unimation Puma 560 (Corke, Robotics Toolbox mdl_puma560, no pedestal)
units: {length: m, angle: deg}
convention: standard_dh
joints:
  - {type: revolute, a: 0,      d: 0,       alpha: 90,  theta: 0, limits: [-160, 160]}
  - {type: revolute, a: 0.4318, d: 0,       alpha: 0,   theta: 0, limits: [-45, 225]}
  - {type: revolute, a: 0.0203, d: 0.15005, alpha: -90, theta: 0, limits: [-225, 45]}
  - {type: revolute, a: 0,      d: 0.4318,  alpha: 90,  theta: 0, limits: [-110, 170]}
  - {type: revolute, a: 0,      d: 0,       alpha: -90, theta: 0, limits: [-100, 100]}
  - {type: revolute, a: 0,      d: 0,       alpha: 0,   theta: 0, limits: [-266, 266]}
