position_unit: mm
points:
  - {link: nowhere, columns: [lx, ly, lz]}
  - {link: head_2_link, columns: [hx, hy, hz], name: head}
