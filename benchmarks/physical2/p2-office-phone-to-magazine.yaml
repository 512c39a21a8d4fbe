id: p2-office-phone-to-magazine
scene: scenes/office_supply_shelf.yaml
category: flat
instruction: "move the phone from the notebook onto the magazine"
expect:
  - all: [["on", phone, magazine], ["off", phone, notebook]]
why: "the magazine already carries the wallet; the phone must go beside it on the magazine, not on the wallet"
tags: ["flat-on-flat", "crowded-support"]
