# Case 7 (paper IV-A): greedy is stuck. The orange block hides the target;
# inside the shelf it can only go to places where it still hides part of
# the target, and the greedy utility prefers those cheap partial reveals to
# the -200 of taking it out, so greedy shuffles it until the step cap. The
# optimum is MOVE_OUTSIDE(1), DECLARE_FIND(0) (-190.5).
description: greedy shuffles the orange block; it must go outside
target: pink_blue
objects:
  - {type: pink_blue, x: 1, y: 8, theta: 0}
  - {type: orange_block, x: 6, y: 8, theta: 0}
  - {type: green_block, x: 10, y: 2, theta: 0}
  - {type: purple_cup, x: 10, y: 14, theta: 0}
  - {type: yellow_blue, x: 3, y: 2, theta: 0}
  - {type: pink_cylinder, x: 3, y: 14, theta: 0}
