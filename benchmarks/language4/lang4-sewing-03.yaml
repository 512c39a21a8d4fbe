id: lang4-sewing-03
scene: scenes/sewing_table.yaml
instruction: "Could you put the thimble in the tin? There's a ball of wool in it, just take that out if you need to."
expect:
  - all: [["on", "thimble", "button_tin"]]
may_move: [wool]
why: "the wool ball fills the middle of the tin; the ring left around it (1.7 cm) is narrower than the 2 cm thimble and the wool is not stackable"
category: making-room
tags: [may-move, container-full, polite, pronoun]
