# Case 1 (paper IV-A): the target and a yellow_blue both partly hidden, so
# that only their blue halves show and either may be the target. The orange
# block hides the pink_blue's pink (left) half, the green block the
# yellow_blue's yellow half (occlusion level 5 each: the synthetic table
# reads both as yellow_blue half the time). An optimal planner uncovers one
# of them with the cheaper sideways move, looks, and then either declares it
# or uncovers the other one.
description: target and yellow_blue both half hidden, only blue visible
target: pink_blue
objects:
  - {type: pink_blue, x: 1, y: 5, theta: 0}
  - {type: yellow_blue, x: 1, y: 11, theta: 0}
  - {type: orange_block, x: 6, y: 3, theta: 0}
  - {type: green_block, x: 6, y: 10, theta: 0}
