id: bar-11
scene: scenes/bar_counter.yaml
category: relation-ref
instruction: "move the glass closest to the cutting board onto the tray"
expect:
  - all: [["on", tumbler_2, tray]]
why: "clear tumbler is ~2 cm from the board, the pint glass ~7.5 cm"
