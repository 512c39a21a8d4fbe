id: craft-08
scene: scenes/craft_table.yaml
category: relation-ref
instruction: "put the paint pot closest to the tin in the basket"
expect:
  - all: [["on", paint_pot_2, basket]]
why: "green pot is ~1.5-2 cm from the tin, the white ~5 cm, the red ~7.5 cm"
