# Case 4 (paper IV-A): a blocking chain of two moves. The yellow_blue hides
# the pink_blue completely and the pink_cylinder hides part of the
# yellow_blue, so the yellow_blue cannot be grasped. The cylinder must go
# first, far enough to the right that the yellow_blue then has a free,
# unoccluded place; then the yellow_blue moves and the target is declared.
description: blocking chain, cylinder then yellow_blue
target: pink_blue
objects:
  - {type: pink_blue, x: 1, y: 8, theta: 0}
  - {type: yellow_blue, x: 5, y: 8, theta: 0}
  - {type: pink_cylinder, x: 9, y: 10, theta: 0}
  - {type: orange_block, x: 9, y: 2, theta: 0}
