position_unit: mm
points:
  - {link: left_board, columns: [lx, ly, lz]}
  - {link: pelvis, columns: [hx, hy, hz], name: head}
