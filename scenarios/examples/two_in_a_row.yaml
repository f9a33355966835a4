# A pink_blue partly hidden behind an equally tall yellow_blue in front of
# it: a third of it, most of its blue half, is hidden (ratio 1/3, level 3).
description: pink_blue a third hidden behind a yellow_blue
target: pink_blue
objects:
  - {type: pink_blue, x: 3, y: 8, theta: 0}
  - {type: yellow_blue, x: 7, y: 10, theta: 0}
