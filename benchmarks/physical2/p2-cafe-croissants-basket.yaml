id: p2-cafe-croissants-basket
scene: scenes/cafe_counter.yaml
category: container
instruction: "put the croissants in the bread basket"
expect:
  - all: [["on", croissant, bread_basket]]
why: "both croissants, taken off the tray, fit side by side in the 25 x 16 cm basket"
tags: ["several", "rectangular", "from-support"]
