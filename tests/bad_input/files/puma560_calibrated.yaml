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

# Calibrated by kinegen: simulated TRUE errors (seed 1); hidden from calibration
# Identified error parameters (translations in m, rotations in deg).
errors:
  eps_x0: -0.00019632039726390877
  eps_y0: -1.9995811951279765e-05
  eps_z0: 0.00034856881743341013
  eps_p0: -0.037342176950271755
  eps_r0: -0.1192719365564238
  eps_s0: -0.008197027848205744
  eps_x1: 0.000983524122072019
  eps_y1: 0.0005079918414037208
  eps_z1: 5.964197299430863e-05
  eps_p1: -0.12882181557843075
  eps_r1: -0.09724316122154422
  eps_s1: 0.10118563395555465
  eps_x2: -0.0007734756903337245
  eps_y2: -0.000251408333984463
  eps_z2: 0.00046374428554280943
  eps_p2: -0.09407866294664624
  eps_r2: -0.26169308425029353
  eps_s2: -0.02889946544241152
  eps_x3: 0.0004993325388952723
  eps_y3: -0.00042907726507528316
  eps_z3: -0.0009541425126162997
  eps_p3: -0.06093082423903424
  eps_r3: -0.10911151323133306
  eps_s3: -0.050276191880703106
  eps_x4: 0.0005189908337846503
  eps_y4: 0.000683906423075948
  eps_z4: -0.0002441623842945621
  eps_p4: 0.19485907162141752
  eps_r4: -0.35846863226420544
  eps_s4: 0.10559520375697555
  eps_x5: 0.00019950627859539037
  eps_y5: -0.0006369236306799109
  eps_z5: -0.0001434307391257226
  eps_p5: 0.12725537832112818
  eps_r5: -0.04956699924222407
  eps_s5: 0.08016948548785034
  eps_x6: -0.0002000550766188427
  eps_y6: 8.529284003012027e-06
  eps_z6: 4.619729000961551e-05
  eps_p6: 0.00018303747353486018
  eps_r6: 0.10038364313610974
  eps_s6: 0.025357074042709538
