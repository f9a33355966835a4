# An orange block at the back, hidden by two objects in front whose own
# projections overlap: the union is counted once (ratio 0.92, level 9).
description: two overlapping occluders in front of an orange block
target: pink_blue
objects:
  - {type: orange_block, x: 2, y: 8, theta: 0}
  - {type: pink_blue, x: 6, y: 7, theta: 0}
  - {type: green_block, x: 10, y: 9, theta: 0}
