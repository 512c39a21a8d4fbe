id: p2-office-stack-boxes
scene: scenes/office_supply_shelf.yaml
category: stack
instruction: "stack the boxes"
expect:
  - all: [["on", box_staples, box_cards], ["on", box_clips, box_staples]]
why: "no order given; index-card box (13 x 9) at the bottom, staples (10 x 6) next, paper clips (6 x 4) on top"
tags: ["unordered", "size-order"]
