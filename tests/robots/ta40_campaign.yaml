# A calibrated TA-40 of a simulated 80-pose campaign (issue 40's benchmark and tests):
# true errors of 0.3 mm and 0.02 degree per frame, position measurements with 0.02 mm noise,
# identified by kinegen and written as `kinegen calibrate --out` writes it:
#   kinegen simulate ta40 --poses 80 --noise 0.02 --translation-error 0.3 --rotation-error 0.02 --seed 7 \
#       --out ta40.csv --truth-out ta40_truth.yaml
#   kinegen calibrate ta40 --measurements ta40.csv --out ta40_campaign.yaml
# (then the name changed to ta40_campaign, and the nominal_hash line left out: it hashes the name).
# TA-40 subsea hydraulic manipulator (Petrobras ROV arm), Table 1 of the seed
# (../shared/reference/ta40-chapter.txt, section 4.3.7). Table 1 is the source of
# truth: the prose's alpha1 = -90 is a typo. The tool point is the origin of
# frame 6, 360 mm along the joint-6 axis.
name: ta40_campaign
description: TA-40 hydraulic manipulator, 6R, spherical wrist (seed Table 1)
units: {length: mm, angle: deg}
convention: standard_dh
# The seed's rule (section 4.5): of the IK solutions inside the limits, the one
# with the elbow above the shoulder-wrist line, then the nearest to the current
# configuration.
ik: {prefer: [elbow_up]}
joints:
  # Joint 1 limits are from the seed (section 4.5: -10 to 90 deg).
  - {name: shoulder_yaw, type: revolute, a: 115, d: 0, alpha: 90, theta: 0, limits: [-10, 90]}
  # ASSUMPTION: the seed gives no limits for joints 2-6; these are plausible
  # ranges for the arm (elbow-up working envelope, wrist nearly a full turn).
  - {name: shoulder_pitch, type: revolute, a: 753, d: 0, alpha: 0, theta: 0, limits: [-90, 90]}
  - {name: elbow, type: revolute, a: 188, d: 0, alpha: 90, theta: 0, limits: [-150, 150]}
  - {name: forearm_roll, type: revolute, a: 0, d: 747, alpha: -90, theta: 0, limits: [-180, 180]}
  - {name: wrist_pitch, type: revolute, a: 0, d: 0, alpha: 90, theta: 0, limits: [-120, 120]}
  - {name: wrist_roll, type: revolute, a: 0, d: 360, alpha: 0, theta: 0, limits: [-180, 180]}

# Calibrated by kinegen: 80 position measurements from ta40.csv, method lm, loss none, residual RMS 1.4 -> 0.03399 mm
# Identified error parameters (translations in mm, rotations in deg).
errors:
  eps_x0: 0.25687887222392003
  eps_y0: -0.29012163077130504
  eps_p0: 0.029159068805614304
  eps_s0: -0.017355552463845306
  eps_x1: -0.15235051430908064
  eps_y1: 0.42346907383039323
  eps_p1: 0.012713555008366547
  eps_s1: -0.014669589804969782
  eps_x2: -0.4354583505071256
  eps_y2: -0.7322746519468782
  eps_p2: 0.027360042949586477
  eps_s2: -0.0002524370013376708
  eps_x3: 0.2760696733946417
  eps_y3: -0.02773269304141967
  eps_p3: -0.00412748507418547
  eps_s3: -0.018577987867813846
  eps_x4: 0.13505059903729597
  eps_y4: -0.5584290509029854
  eps_p4: -0.02306960592608309
  eps_s4: 0.04531238756067926
  eps_x5: -0.18253377881136923
  eps_y5: -0.06008628176374531
  eps_x6: 0.0661398644125665
  eps_y6: -0.4104870626032628
  eps_z6: 0.3315147428536885
