position_unit: mm
points:
  - {link: left_board, columns: [lx, ly, lz]}
  - {link: head_2_link, columns: [hx, hy, hz], name: head}
