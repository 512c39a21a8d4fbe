id: craft-07
scene: scenes/craft_table.yaml
category: verb
instruction: "line up the paint pots from left to right: white, red, green"
expect:
  - all: [[left_of, paint_pot_3, paint_pot_1], [left_of, paint_pot_1, paint_pot_2]]
why: "white left of red, red left of green (red/green already in that order)"
