id: p2-office-wallet-off
scene: scenes/office_supply_shelf.yaml
category: flat
instruction: "take the wallet off the magazine"
expect:
  - all: [["off", wallet, magazine]]
tags: ["flat-on-flat", "take-off"]
