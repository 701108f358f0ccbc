# UR10 (CB-series) with the IPA dataset's T-Mac reflector on the flange:
# the nominal standard DH table of ../shared/data/realdata/ipa_ur10_landgraf/nominal/ur10_dh.csv,
# and the tracker's point about 93 mm along the flange z axis (that dataset's README).
name: ur10_tmac
description: UR10 with the T-Mac tracker target, nominal DH
units: {length: mm, angle: rad}
convention: standard_dh
tool: {xyz: [0, 0, 93]}
joints:
  - {name: shoulder_pan, type: revolute, a: 0, d: 127.3, alpha: 1.5707963267948966, theta: 0, limits: [-6.2832, 6.2832]}
  - {name: shoulder_lift, type: revolute, a: -612.0, d: 0, alpha: 0, theta: 0, limits: [-6.2832, 6.2832]}
  - {name: elbow, type: revolute, a: -572.3, d: 0, alpha: 0, theta: 0, limits: [-3.1416, 3.1416]}
  - {name: wrist_1, type: revolute, a: 0, d: 163.941, alpha: 1.5707963267948966, theta: 0, limits: [-6.2832, 6.2832]}
  - {name: wrist_2, type: revolute, a: 0, d: 115.7, alpha: -1.5707963267948966, theta: 0, limits: [-6.2832, 6.2832]}
  - {name: wrist_3, type: revolute, a: 0, d: 92.2, alpha: 0, theta: 0, limits: [-6.2832, 6.2832]}
