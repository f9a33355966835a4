# Stand-in for the paper's test case 2 (a one-move optimum) until the
# planner's scenarios/case2.yaml is merged: the pink_blue target at the back
# is mostly hidden by a yellow_blue in front of it; moving the yellow_blue
# aside shows it.
description: pink_blue hidden behind a yellow_blue, one move reveals it
target: pink_blue
objects:
  - {type: pink_blue, x: 2, y: 8, theta: 0}
  - {type: yellow_blue, x: 7, y: 8, theta: 0}
  - {type: green_block, x: 4, y: 14, theta: 0}
