# Case 8 (paper IV-A, Fig. 5 bottom): greedy loops moving the orange block
# from side to side. The orange block hides the target; every place it can
# reach inside (unhidden) still covers part of the target, so greedy shifts
# it to and fro. Moving the pink_cylinder first (to cell (10, 1) or (10, 3))
# frees a place at the left front, behind nothing, where the orange block
# uncovers the target completely: two moves, then DECLARE_FIND(0).
description: greedy loops with the orange block; the cylinder must move first
target: pink_blue
objects:
  - {type: pink_blue, x: 1, y: 8, theta: 0}
  - {type: orange_block, x: 6, y: 8, theta: 0}
  - {type: pink_cylinder, x: 10, y: 2, theta: 0}
  - {type: green_block, x: 10, y: 14, theta: 0}
