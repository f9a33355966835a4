# Case 6 (paper IV-A): an object must go outside for lack of room. The
# orange block hides the target and the shelf is so full that it has no
# free place inside where it is not itself hidden; the optimum is
# MOVE_OUTSIDE(1) and DECLARE_FIND(0): -200 + 0.95 * 10 = -190.5.
description: the orange block has to leave the shelf
target: pink_blue
objects:
  - {type: pink_blue, x: 1, y: 8, theta: 0}
  - {type: orange_block, x: 6, y: 8, theta: 0}
  - {type: green_block, x: 10, y: 2, theta: 0}
  - {type: purple_cup, x: 10, y: 14, theta: 0}
  - {type: yellow_blue, x: 2, y: 2, theta: 0}
  - {type: pink_cylinder, x: 2, y: 14, theta: 0}
  - {type: green_block, x: 10, y: 8, theta: 0}
