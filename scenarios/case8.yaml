# Case 8 (paper IV-A, Fig. 5 bottom): greedy loops. The orange block hides
# the target; none of its 10 valid places inside the shelf uncovers the
# target (each still covers part of it, or the block would be hidden
# there). Moving the pink_cylinder first, to MOVE_INSIDE(2, 6, 1) (9
# cells), frees a place at the left front where the orange block uncovers
# the target completely, MOVE_INSIDE(1, 10, 4) (12 cells); then
# DECLARE_FIND(0): -9 - 0.95 * 12 + 0.95^2 * 10 = -11.375, the optimum
# within the action filter. Greedy prefers the orange block's partial
# reveals to the cylinder's move; the paper's greedy then shifted the green
# block to and fro until the step cap, and ours, which makes no move that
# buys nothing (one look per view, docs/planner.md), takes the orange block
# outside.
description: greedy loops; the cylinder must move first
target: pink_blue
objects:
  - {type: pink_blue, x: 1, y: 8, theta: 0}
  - {type: orange_block, x: 6, y: 8, theta: 0}
  - {type: pink_cylinder, x: 10, y: 2, theta: 0}
  - {type: green_block, x: 10, y: 14, theta: 0}
