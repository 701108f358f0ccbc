units: {length: mm, angle: rad}
frames:
  - {series: "ta40_exact.csv", xyz: [0, 0, 0], rpy: [0, 0, 0], stddev: [0, 0, 0, 0, 0, 0], rms: 0, rows: 10,
     registration: {xyz: [0, 0], rpy: [0, 0, 0]}}
