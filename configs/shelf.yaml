# The shelf interior and its placement grid (docs/design.md section 3).
# x = 0 is the back wall, x = depth_cm the open front; y = 0 the left wall.
shelf:
  depth_cm: 24      # L along x
  width_cm: 34      # along y
  height_cm: 30
  cell_cm: 2        # an object's centre sits at a cell centre
  cells_x: 12
  cells_y: 17
  theta_levels: 10  # 36 degrees each, about z
