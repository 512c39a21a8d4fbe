id: p2-office-wallet-notebook
scene: scenes/office_supply_shelf.yaml
category: flat
instruction: "put the wallet on the notebook next to the phone"
expect:
  - all: [["on", wallet, notebook], [beside, wallet, phone]]
tags: ["flat-on-flat"]
