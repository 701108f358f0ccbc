# A calibrated UR5 of a simulated 80-pose campaign (issue 40's benchmark and tests):
# true errors of 0.0003 m and 0.02 degree per frame, position measurements with 0.00002 m noise,
# identified by kinegen and written as `kinegen calibrate --out` writes it:
#   kinegen simulate ur5 --poses 80 --noise 0.00002 --translation-error 0.0003 --rotation-error 0.02 --seed 7 \
#       --out ur5.csv --truth-out ur5_truth.yaml
#   kinegen calibrate ur5 --measurements ur5.csv --out ur5_campaign.yaml
# (then the name changed to ur5_campaign, and the nominal_hash line left out: it hashes the name).
# Universal Robots UR5, standard DH from the manufacturer's published
# parameters (metres). Every joint turns +-360 degrees.
name: ur5_campaign
description: Universal Robots UR5 (published DH parameters)
units: {length: m, angle: deg}
convention: standard_dh
joints:
  - {type: revolute, a: 0,        d: 0.089159, alpha: 90,  theta: 0, limits: [-360, 360]}
  - {type: revolute, a: -0.425,   d: 0,        alpha: 0,   theta: 0, limits: [-360, 360]}
  - {type: revolute, a: -0.39225, d: 0,        alpha: 0,   theta: 0, limits: [-360, 360]}
  - {type: revolute, a: 0,        d: 0.10915,  alpha: 90,  theta: 0, limits: [-360, 360]}
  - {type: revolute, a: 0,        d: 0.09465,  alpha: -90, theta: 0, limits: [-360, 360]}
  - {type: revolute, a: 0,        d: 0.0823,   alpha: 0,   theta: 0, limits: [-360, 360]}

# Calibrated by kinegen: 80 position measurements from ur5.csv, method lm, loss none, residual RMS 0.001233 -> 3.374e-05 m
# Identified error parameters (translations in m, rotations in deg).
errors:
  eps_x0: 0.0002625332650540825
  eps_y0: -0.00029271561130185666
  eps_p0: 0.029038356430723125
  eps_s0: -0.01748500050170929
  eps_x1: -0.00015672599843298928
  eps_y1: 0.00042298226410249906
  eps_p1: 0.012656403279653996
  eps_s1: -0.01473668044097161
  eps_x2: -0.0004307834871147307
  eps_y2: -0.00012080212285850977
  eps_p2: 0.02809667122227748
  eps_s2: -0.0004200495367712343
  eps_x3: 0.00027898760429875607
  eps_y3: -6.300322813090497e-05
  eps_p3: -0.003434096755819787
  eps_s3: 0.01672480649550447
  eps_x4: 0.00014076414057079045
  eps_y4: 0.000338459186027548
  eps_p4: -0.025354845220626223
  eps_s4: -0.04271597889440386
  eps_x5: 7.630116581537171e-05
  eps_y5: -0.00021239273446430984
  eps_x6: 6.759142280472278e-05
  eps_y6: -0.00040609676834200937
  eps_z6: 0.0003309386056936751
