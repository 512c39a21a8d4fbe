id: p2-laundry-towel-pile
scene: scenes/laundry_table.yaml
category: stack
instruction: "pile the washcloth and the hand towel up"
expect:
  - all: [["on", washcloth, hand_towel]]
why: "no order given; the smaller washcloth belongs on the bigger hand towel"
tags: ["unordered", "size-order"]
