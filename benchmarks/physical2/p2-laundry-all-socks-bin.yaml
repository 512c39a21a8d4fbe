id: p2-laundry-all-socks-bin
scene: scenes/laundry_table.yaml
category: container
instruction: "put all the socks in the bin"
expect:
  - all: [["on", socks, laundry_bin]]
why: "all three pairs, including the grey pair that is now in the basket, go into the rectangular bin"
tags: ["several", "from-container", "label-plural"]
