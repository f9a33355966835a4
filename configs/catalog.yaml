# The six object types of docs/design.md section 3, told apart by colour alone.
# Box sizes: length_cm along the object's local x, width_cm along local y.
# Two-tone objects split at local y = 0: negative_y is the y < 0 half.
# core::Catalog::Default() holds the same values (a test checks they agree).
types:
  - name: pink_blue
    shape: box
    length_cm: 4
    width_cm: 6
    height_cm: 12
    colours:
      - {region: negative_y, rgb: [236, 96, 160]}
      - {region: positive_y, rgb: [40, 90, 210]}
  - name: yellow_blue
    shape: box
    length_cm: 4
    width_cm: 6
    height_cm: 12
    colours:
      - {region: negative_y, rgb: [235, 210, 40]}
      - {region: positive_y, rgb: [40, 90, 210]}
  - name: orange_block
    shape: box
    length_cm: 6
    width_cm: 10
    height_cm: 10
    colours:
      - {region: all, rgb: [240, 130, 30]}
  - name: pink_cylinder
    shape: cylinder
    diameter_cm: 5
    height_cm: 11
    colours:
      - {region: all, rgb: [236, 96, 160]}
  - name: green_block
    shape: box
    length_cm: 4
    width_cm: 8
    height_cm: 8
    colours:
      - {region: all, rgb: [60, 170, 70]}
  - name: purple_cup
    shape: cylinder
    diameter_cm: 6
    height_cm: 9
    colours:
      - {region: all, rgb: [130, 60, 170]}
