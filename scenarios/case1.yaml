# Case 1 (paper IV-A): the target and a yellow_blue both partly hidden, so
# that only their blue halves show and either may be the target. From the
# level camera (z = 12 cm, the boxes' height; docs/decisions-datagen.md) only
# a 12 cm object hides the top of a 12 cm box, and only the two-tone boxes
# are that tall: a yellow_blue (object 2) stands in front of the pink_blue's
# pink (left) half and another (object 3) in front of the yellow_blue's
# yellow (left) half; both are seen nearly whole (level 1), so their own
# type is all but plain. Rendered from the default camera no pixel of the pink or yellow half shows
# (datagen_case1_view_test). The green block in front touches both
# occluders, so neither can be grasped until it moves. Model occlusion: the
# pink_blue 0.89 (level 8: the synthetic table reads it as yellow_blue 80 %
# of the time), the yellow_blue 0.67 (level 6), the occluders 0.11.
# Knowing the types, the optimum is MOVE_INSIDE(4, 10, 9) (the green block
# off both occluders), MOVE_INSIDE(2, 10, 2) (the occluder off the pink
# half) and DECLARE_FIND(0): -6.475. Not knowing them, an optimal planner
# frees the occluders, uncovers one box, looks, and then either declares it
# or uncovers the other one as well. Greedy can shuttle the green block
# between (10, 2) and (10, 3), both still in front of the pink half's
# occluder, until the step cap.
description: target and yellow_blue both half hidden behind 12 cm boxes, only blue visible
target: pink_blue
objects:
  - {type: pink_blue, x: 1, y: 5, theta: 0}
  - {type: yellow_blue, x: 1, y: 11, theta: 0}
  - {type: yellow_blue, x: 6, y: 4, theta: 0}
  - {type: yellow_blue, x: 6, y: 10, theta: 0}
  - {type: green_block, x: 10, y: 7, theta: 0}
