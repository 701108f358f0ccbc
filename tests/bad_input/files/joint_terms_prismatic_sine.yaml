# Stanford arm (Scheinman), standard DH as in Corke's Robotics Toolbox
# (mdl_stanford), metres. Joint 3 is prismatic: its variable adds to d3; the
# toolbox's travel is 12 to 50 inches.
name: stanford_prismatic_sine
description: Stanford arm, RRPRRR, spherical wrist (Corke, Robotics Toolbox mdl_stanford)
units: {length: m, angle: deg}
convention: standard_dh
joints:
  - {type: revolute,  a: 0, d: 0.412, alpha: -90, theta: 0,   limits: [-170, 170]}
  - {type: revolute,  a: 0, d: 0.154, alpha: 90,  theta: 0,   limits: [-170, 170]}
  - {type: prismatic, a: 0, d: 0,     alpha: 0,   theta: -90, limits: [0.3048, 1.27]}
  - {type: revolute,  a: 0, d: 0,     alpha: -90, theta: 0,   limits: [-170, 170]}
  - {type: revolute,  a: 0, d: 0,     alpha: 90,  theta: 0,   limits: [-90, 90]}
  - {type: revolute,  a: 0, d: 0.263, alpha: 0,   theta: 0,   limits: [-170, 170]}
joint_terms:
  sine: [0, 0, 1e-3, 0, 0, 0]
