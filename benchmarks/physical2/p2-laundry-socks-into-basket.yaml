id: p2-laundry-socks-into-basket
scene: scenes/laundry_table.yaml
category: container
instruction: "put the white socks and the black socks in the basket with the grey ones"
expect:
  - all: [["on", socks_white, laundry_basket], ["on", socks_black, laundry_basket]]
why: "the oval basket already holds the grey pair; the two new pairs must fit beside it inside the elliptic inner outline, not on top of it (socks are round)"
tags: ["already-holds", "several", "oval"]
