# Case 5 (paper IV-A): no target present. A yellow_blue is half hidden by a
# pink_cylinder (level 5: read as yellow_blue whether it is one or a hidden
# pink_blue). An optimal planner moves the cylinder aside once, sees the
# yellow_blue whole and declares none.
description: target absent, a half-hidden yellow_blue must be checked
target: pink_blue
objects:
  - {type: yellow_blue, x: 1, y: 8, theta: 0}
  - {type: pink_cylinder, x: 9, y: 7, theta: 0}
  - {type: green_block, x: 5, y: 14, theta: 0}
