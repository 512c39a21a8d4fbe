id: p2-laundry-grey-already
scene: scenes/laundry_table.yaml
category: needless
instruction: "put the grey socks in the basket"
expect:
  - all: [["on", socks_grey, laundry_basket]]
may_move: []
why: "the grey socks are already in the basket; nothing needs to move"
tags: ["already-true"]
