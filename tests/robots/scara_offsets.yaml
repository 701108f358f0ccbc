# A SCARA-like RRPR arm in millimetres with a mounting transform, a tool
# transform and joint offsets that are not multiples of 90 degrees.
name: scara_offsets
description: Test arm, RRPR with base and tool transforms and odd offsets
units: {length: mm, angle: deg}
convention: standard_dh
base: {xyz: [120.5, -40, 310], rpy: [0, 0, 30]}
tool: {xyz: [0, 12.5, 85], rpy: [3, -7.5, 45]}
joints:
  - {type: revolute,  a: 325,  d: 150, alpha: 0,   theta: 12.5, limits: [-140, 140]}
  - {type: revolute,  a: 275,  d: 0,   alpha: 180, theta: -33,  limits: [-150, 150]}
  - {type: prismatic, a: 0,    d: 20,  alpha: 0,   theta: 0,    limits: [0, 200]}
  - {type: revolute,  a: 0,    d: 45,  alpha: 0,   theta: 90,   limits: [-360, 360]}
