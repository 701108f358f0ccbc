units: {length: m}
points:
  - {columns: ["x", "y", "z"], xyz: [0, 0, 0.1], stddev: [0, 0, 0], rms: 0, rows: 2}
  - {columns: ["x2", "y2", "z2"], xyz: [0, 0.05, 0.1], stddev: [0, 0, 0], rms: 0, rows: 2}
