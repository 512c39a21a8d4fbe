id: p2-office-pile-sticky
scene: scenes/office_supply_shelf.yaml
category: stack
instruction: "pile up the sticky notes"
expect:
  - all: [["on", sticky_pink, sticky_yellow], ["on", sticky_green, sticky_pink]]
why: "no order given; pads of 10, 7.6 and 5 cm: biggest at the bottom"
tags: ["unordered", "size-order", "flat-ish"]
