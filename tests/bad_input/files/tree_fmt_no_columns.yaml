position_unit: mm
points:
  - {link: left_board}
