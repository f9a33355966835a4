# No pink_blue on the shelf: a yellow_blue whose yellow half is mostly hidden
# behind a purple cup, so that what shows is mostly blue, like the target.
description: target absent, a look-alike partly hidden
target: pink_blue
objects:
  - {type: yellow_blue, x: 2, y: 8, theta: 0}
  - {type: purple_cup, x: 7, y: 7, theta: 0}
  - {type: pink_cylinder, x: 8, y: 13, theta: 0}
