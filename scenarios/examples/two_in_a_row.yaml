# A pink_blue half hidden behind a taller yellow_blue standing in front of it.
description: pink_blue behind a yellow_blue shifted by half its width
target: pink_blue
objects:
  - {type: pink_blue, x: 3, y: 8, theta: 0}
  - {type: yellow_blue, x: 7, y: 9, theta: 0}
